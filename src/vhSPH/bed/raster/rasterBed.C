/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "rasterBed.H"
#include "sphDictionaryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(rasterBed, 0);
    addToRunTimeSelectionTable(sphBed, rasterBed, dictionary);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The format named by the file's extension (empty if none is)
Foam::word formatOf(const Foam::fileName& f)
{
    const Foam::fileName g(f.hasExt("gz") ? f.lessExt() : f);
    if (g.hasExt("asc")) return "esriAscii";
    for (const char* e : {"xyz", "txt", "dat", "csv"})
    {
        if (g.hasExt(e)) return "xyz";
    }
    return Foam::word::null;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rasterBed::rasterBed
(
    const dictionary& dict,
    const label dim,
    const boundBox& domain
)
:
    sphBed(dict, dim),
    file_(),
    format_(),
    grid_()
{
    sphDict::checkKeywords
    (
        dict, {"type", "file", "format", "scale", "offset", "smoothing",
            "sampling", "samplingSpacing",
            "samplingTables"}
    );
    file_ = caseFile("file");
    const word guess(formatOf(file_));
    if (guess.empty() && !dict.found("format", keyType::LITERAL))
    {
        sphDict::badValue
        (
            dict, "format",
            "esriAscii or xyz (the extension of " + file_
          + " does not tell: .asc is esriAscii; .xyz, .txt, .dat, .csv xyz)",
            "(missing)"
        );
    }
    format_ =
        guess.empty()
      ? sphDict::getChoice(dict, "format", {"esriAscii", "xyz"})
      : sphDict::getChoiceOrDefault(dict, "format", guess, {"esriAscii", "xyz"});

    const scalar scale(dict.getOrDefault<scalar>("scale", 1));
    const scalar offset(dict.getOrDefault<scalar>("offset", 0));
    if (!std::isfinite(scale) || scale == 0)
    {
        sphDict::badValue(dict, "scale", "a non-zero number", Foam::name(scale));
    }

    grid_ =
        format_ == "esriAscii"
      ? readEsriAscii(scale, offset)
      : readPointList(scale, offset);

    const scalar sigma = sphDict::getNonNegativeOrDefault(dict, "smoothing", 0);
    if (sigma > 0)
    {
        grid_ = grid_.smoothed(sigma);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::rasterBed::values
(
    const UList<point>& x,
    const label n,
    UList<scalar>& b
) const
{
    // 1-D: b along the line of motion; across it, within the grid
    const scalar yLo = grid_.coverage().min().y();
    const scalar yHi = grid_.coverage().max().y();
    const bool line = dim_ < 2;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        point p(x[i]);
        if (line) p.y() = min(max(p.y(), yLo), yHi);
        b[i] = grid_.value(p);
    }
}


void Foam::rasterBed::values
(
    const UList<point>& x,
    const label n,
    UList<scalar>& b,
    UList<vector>& gradB
) const
{
    const scalar yLo = grid_.coverage().min().y();
    const scalar yHi = grid_.coverage().max().y();
    const bool line = dim_ < 2;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        point p(x[i]);
        if (line) p.y() = min(max(p.y(), yLo), yHi);
        b[i] = grid_.value(p, gradB[i]);
    }
}


Foam::string Foam::rasterBed::description() const
{
    return describe("b");
}


Foam::string Foam::rasterBed::describe(const word& valueName) const
{
    OStringStream os;
    os  << "raster " << file_ << " (" << format_ << "), "
        << grid_.description(valueName).c_str();
    return os.str();
}


// ************************************************************************* //
