// The SPH model of the case: constant/sphProperties, constant/g,
// constant/sphWalls and the cloud of the start time
Foam::sphCase sph(runTime, mesh);
