/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    Include between setRootCase.H and createTime.H: in a parallel run, a
    time directory that this solver wrote (it has uniform/vhSPHState) in
    some processor directories but not in all is what an interrupted write
    leaves (each processor renames its own directory into place): the
    master moves it aside and removes it, with a warning, so that every
    processor starts from the same time (OpenFOAM stops when they differ)
    and startFrom latestTime never picks a time that one processor lacks.

\*---------------------------------------------------------------------------*/

if (Foam::Pstream::parRun())
{
    if (Foam::Pstream::master())
    {
        const Foam::fileName root(args.rootPath()/args.globalCaseName());
        const Foam::label nProcs = Foam::Pstream::nProcs();
        Foam::HashTable<Foam::label> count;
        for (Foam::label proci = 0; proci < nProcs; ++proci)
        {
            const Foam::fileName dir(root/("processor" + Foam::name(proci)));
            for (const Foam::instant& t : Foam::Time::findTimes(dir))
            {
                ++count(t.name(), 0);
            }
        }
        forAllConstIters(count, iter)
        {
            if (iter.val() == nProcs)
            {
                continue;
            }
            for (Foam::label proci = 0; proci < nProcs; ++proci)
            {
                const Foam::fileName dir
                (
                    root/("processor" + Foam::name(proci))
                );
                const Foam::fileName t(dir/iter.key());
                if (Foam::isFile(t/"uniform"/"vhSPHState"))
                {
                    WarningInFunction
                        << "Time " << iter.key() << " is in " << iter.val()
                        << " of the " << nProcs << " processor directories"
                        << " (an interrupted write): removing " << t << endl;
                    const Foam::fileName away
                    (
                        dir/("vhSPH-removing-" + iter.key())
                    );
                    if (Foam::mv(t, away))
                    {
                        Foam::rmDir(away);
                    }
                }
            }
        }
    }
    Foam::label done = 1;
    Foam::reduce(done, Foam::sumOp<Foam::label>());
}

// ************************************************************************* //
