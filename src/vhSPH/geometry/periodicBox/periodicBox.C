/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "periodicBox.H"
#include "sphDictionaryChecks.H"
#include "Pair.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::periodicBox Foam::periodicBox::read
(
    const dictionary& dict,
    const boundBox& bounds,
    const label dim
)
{
    periodicBox box;
    if (!dict.found("periodic", keyType::LITERAL))
    {
        return box;
    }
    const dictionary& pd = sphDict::subDict(dict, "periodic");
    sphDict::checkKeywords(pd, {"x", "y", "z"});

    const wordList dirs({"x", "y", "z"});
    forAll(dirs, k)
    {
        if (!pd.found(dirs[k], keyType::LITERAL))
        {
            continue;
        }
        if (k >= dim)
        {
            FatalIOErrorInFunction(pd)
                << "Periodic direction '" << dirs[k] << "' in " << pd.name()
                << " is not a direction of motion (nDimensions "
                << dim << ")" << nl << exit(FatalIOError);
        }
        ITstream& is = pd.lookup(dirs[k], keyType::LITERAL);
        if (is.size() == 1)
        {
            box.length[k] = sphDict::getPositive(pd, dirs[k]);
            box.origin[k] = bounds.valid() ? bounds.min()[k] : 0;
        }
        else
        {
            const Pair<scalar> range(pd.get<Pair<scalar>>(dirs[k]));
            if (!(range.second() > range.first()))
            {
                sphDict::badValue
                (
                    pd, dirs[k], "a length or a range (min max) with max > min",
                    "(" + Foam::name(range.first()) + " "
                  + Foam::name(range.second()) + ")"
                );
            }
            box.origin[k] = range.first();
            box.length[k] = range.second() - range.first();
        }
    }
    return box;
}


// ************************************************************************* //
