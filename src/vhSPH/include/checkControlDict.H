/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    Include between setRootCase.H and createTime.H: checks the entries of
    system/controlDict that OpenFOAM's Time divides by or steps with, so
    that a zero or negative value is a clear FatalIOError naming the file
    and the entry rather than a floating-point exception inside Time.

\*---------------------------------------------------------------------------*/

{
    const Foam::fileName controlDictFile
    (
        args.rootPath()/args.globalCaseName()/Foam::word("system")
       /Foam::word("controlDict")
    );
    if (Foam::isFile(controlDictFile))
    {
        Foam::IFstream is(controlDictFile);
        const Foam::dictionary cd(is);

        const Foam::word writeControl
        (
            cd.getOrDefault<Foam::word>("writeControl", "timeStep")
        );
        if
        (
            writeControl == "runTime" || writeControl == "adjustableRunTime"
         || writeControl == "clockTime" || writeControl == "cpuTime"
        )
        {
            Foam::sphDict::getPositive(cd, "writeInterval");
        }
        else if (writeControl == "timeStep")
        {
            Foam::sphDict::getLabelInRange(cd, "writeInterval", 1, Foam::labelMax);
        }
        if (cd.found("deltaT"))
        {
            Foam::sphDict::getPositive(cd, "deltaT");
        }
    }
}

// ************************************************************************* //
