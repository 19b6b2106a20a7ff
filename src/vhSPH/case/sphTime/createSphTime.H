// createTime.H with Foam::sphTime: one name for each write time (see
// sphTime.H)
Foam::Info<< "Create time\n" << Foam::endl;

Foam::sphTime runTime(Foam::Time::controlDictName, args);
