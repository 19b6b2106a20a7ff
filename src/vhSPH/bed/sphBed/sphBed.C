/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphBed.H"
#include "argList.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sphBed, 0);
    defineRunTimeSelectionTable(sphBed, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphBed::sphBed(const dictionary& dict, const label dim)
:
    dict_(dict),
    dim_(dim)
{}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::fileName Foam::sphBed::caseFile
(
    const word& key,
    const fileName& dir
) const
{
    const fileName given(dict_.get<fileName>(key));
    fileName f(given);
    f.expand();
    if (!f.isAbsolute())
    {
        fileName root(argList::envGlobalPath());
        if (root.empty()) root = cwd();
        f = (dir.empty() ? root : root/dir)/f;
    }
    if (!isFile(f))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry '" << key << "' of " << dict_.name() << ": no file "
            << f << " (file " << given << ", relative to the case"
            << (dir.empty() ? std::string() : " and " + dir).c_str() << ")" << nl
            << exit(FatalIOError);
    }
    if (f.hasExt("bz2") || f.hasExt("xz") || f.hasExt("zip"))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry '" << key << "' of " << dict_.name() << ": " << f
            << " is compressed in a format that cannot be read directly;"
            << " decompress it (bunzip2 -k, unxz -k, unzip) or gzip it"
            << nl << exit(FatalIOError);
    }
    return f;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::sphBed::value(const point& p) const
{
    const List<point> x(1, p);
    scalarList b(1, Zero);
    values(x, 1, b);
    return b[0];
}


Foam::boundBox Foam::sphBed::coverage() const
{
    return boundBox(point::uniform(-VGREAT), point::uniform(VGREAT));
}


void Foam::sphBed::checkCovers(const boundBox& domain) const
{
    const boundBox cov(coverage());
    for (direction k = 0; k < min(dim_, label(2)); ++k)
    {
        // a relative tolerance for positions written with fewer digits
        const scalar tol = 1e-9*max(mag(domain.max()[k] - domain.min()[k]), scalar(1));
        if
        (
            domain.min()[k] < cov.min()[k] - tol
         || domain.max()[k] > cov.max()[k] + tol
        )
        {
            const char* axis = k == 0 ? "x" : "y";
            FatalIOErrorInFunction(dict_)
                << "The bed of " << dict_.name()
                << (file().size() ? " (file " + file() + ")" : std::string()).c_str()
                << " does not cover the domain: it is given for " << axis
                << " in [" << cov.min()[k] << ", " << cov.max()[k] << "],"
                << " the background mesh spans [" << domain.min()[k] << ", "
                << domain.max()[k] << "] (its bounds " << domain << ")."
                << " Extend the bed or make the mesh (blockMeshDict) smaller"
                << nl << exit(FatalIOError);
        }
    }
}


// ************************************************************************* //
