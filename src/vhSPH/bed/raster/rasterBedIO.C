/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Description
    Reading the raster files of rasterBed: the ESRI ASCII grid and the x y b
    point list, each value checked.

\*---------------------------------------------------------------------------*/

#include "rasterBed.H"
#include "IFstream.H"
#include "SortableList.H"
#include "HashTable.H"
#include <cstdlib>
#include <cctype>
#include <string>
#include <vector>
#include <map>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- The lines of a text file (gzip too) split in tokens at blanks and
//- commas, without # comments, with their line numbers
class tokenLines
{
    IFstream is_;
    label line_ = 0;

public:

    explicit tokenLines(const fileName& f)
    :
        // IFstream finds name.gz for name
        is_(f.hasExt("gz") ? f.lessExt() : f)
    {}

    bool good() const { return is_.good(); }

    //- The next line with tokens (false at the end)
    bool next(std::vector<std::string>& tokens)
    {
        std::string s;
        tokens.clear();
        while (tokens.empty() && std::getline(is_.stdStream(), s))
        {
            ++line_;
            const auto hash = s.find('#');
            if (hash != std::string::npos) s.resize(hash);
            std::string tok;
            for (const char c : s)
            {
                if (std::isspace(static_cast<unsigned char>(c)) || c == ',')
                {
                    if (tok.size()) tokens.push_back(tok);
                    tok.clear();
                }
                else
                {
                    tok += c;
                }
            }
            if (tok.size()) tokens.push_back(tok);
        }
        return !tokens.empty();
    }

    label line() const { return line_; }
};


//- A whole token as a finite number
bool toNumber(const std::string& s, scalar& v)
{
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return end != s.c_str() && *end == '\0' && std::isfinite(v);
}


//- Lower case
std::string lower(std::string s)
{
    for (char& c : s) c = std::tolower(static_cast<unsigned char>(c));
    return s;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::rasterBed::badFile
(
    const label line,
    const std::string& entry,
    const std::string& what
) const
{
    FatalIOErrorInFunction(dict_)
        << "Raster file " << file_ << " (entry 'file' of " << dict_.name()
        << ", format " << format_ << ")";
    if (line > 0)
    {
        FatalIOError << ", line " << line;
    }
    FatalIOError
        << ": " << entry.c_str() << ": " << what.c_str() << nl
        << exit(FatalIOError);
    std::abort();   // (exit above does not return)
}


Foam::bedGrid Foam::rasterBed::readEsriAscii
(
    const scalar scale,
    const scalar offset
) const
{
    tokenLines in(file_);
    if (!in.good())
    {
        badFile(0, "file", "cannot be opened");
    }

    // The header: keyword value lines, until the first line of numbers
    const wordList known
    ({
        "ncols", "nrows", "xllcorner", "xllcenter", "yllcorner", "yllcenter",
        "cellsize", "dx", "dy", "nodata_value"
    });
    std::map<std::string, scalar> header;
    std::map<std::string, label> headerLine;
    std::vector<std::string> tok;
    bool more = in.next(tok);
    while (more && !std::isdigit(static_cast<unsigned char>(tok[0][0]))
        && tok[0][0] != '-' && tok[0][0] != '+' && tok[0][0] != '.')
    {
        const std::string key(lower(tok[0]));
        if (!known.found(key))
        {
            badFile
            (
                in.line(), tok[0],
                "not an ESRI ASCII grid header entry (expected ncols, nrows,"
                " xllcorner or xllcenter, yllcorner or yllcenter, cellsize"
                " (or dx and dy), NODATA_value)"
            );
        }
        scalar v = 0;
        if (tok.size() != 2 || !toNumber(tok[1], v))
        {
            badFile(in.line(), tok[0], "expected one number after it");
        }
        if (header.count(key))
        {
            badFile(in.line(), tok[0], "given twice");
        }
        header[key] = v;
        headerLine[key] = in.line();
        more = in.next(tok);
    }

    auto need = [&](const char* key) -> scalar
    {
        if (!header.count(key))
        {
            badFile(in.line(), key, "missing from the header");
        }
        return header[key];
    };
    auto count = [&](const char* key) -> label
    {
        const scalar v = need(key);
        if (!(v >= 1) || v != std::floor(v) || v > labelMax/4)
        {
            badFile
            (
                headerLine[key], key,
                "must be a whole number of at least 1, not " + Foam::name(v)
            );
        }
        return label(v);
    };
    auto either = [&](const char* a, const char* b, bool& second) -> scalar
    {
        if (header.count(a) && header.count(b))
        {
            badFile(headerLine[b], std::string(a) + " and " + b, "give one of them");
        }
        second = header.count(b) > 0;
        return second ? need(b) : need(a);
    };
    auto spacing = [&](const char* key) -> scalar
    {
        const scalar v = need(key);
        if (!(v > 0))
        {
            badFile(headerLine[key], key, "must be positive, not " + Foam::name(v));
        }
        return v;
    };

    const label nc = count("ncols");
    const label nr = count("nrows");
    bool xCentre = false, yCentre = false;
    const scalar xll = either("xllcorner", "xllcenter", xCentre);
    const scalar yll = either("yllcorner", "yllcenter", yCentre);
    scalar dx = 0, dy = 0;
    if (header.count("cellsize"))
    {
        if (header.count("dx") || header.count("dy"))
        {
            badFile(headerLine["cellsize"], "cellsize", "give cellsize or dx and dy, not both");
        }
        dx = dy = spacing("cellsize");
    }
    else if (header.count("dx") || header.count("dy"))
    {
        dx = spacing("dx");
        dy = spacing("dy");
    }
    else
    {
        need("cellsize");
    }
    const bool hasNoData = header.count("nodata_value") > 0;
    const scalar noData = hasNoData ? header["nodata_value"] : 0;

    // The values: nrows rows of ncols, the first row the northernmost
    const label n = nc*nr;
    scalarField values(n);
    label k = 0;
    while (more)
    {
        for (const std::string& s : tok)
        {
            scalar v = 0;
            if (!toNumber(s, v))
            {
                badFile
                (
                    in.line(), "value " + Foam::name(k + 1),
                    "'" + s + "' is not a number"
                );
            }
            const label r = k/nc, c = k % nc;
            if (k >= n)
            {
                badFile
                (
                    in.line(), "ncols and nrows",
                    "more values than ncols x nrows = " + Foam::name(nc)
                  + " x " + Foam::name(nr)
                );
            }
            if (hasNoData && v == noData)
            {
                const scalar x = xll + (c + (xCentre ? 0 : 0.5))*dx;
                const scalar y = yll + (nr - 1 - r + (yCentre ? 0 : 0.5))*dy;
                badFile
                (
                    in.line(), "NODATA_value",
                    "a missing value (" + s + ") in row " + Foam::name(r + 1)
                  + ", column " + Foam::name(c + 1) + ", at (" + Foam::name(x)
                  + " " + Foam::name(y) + "): the bed must be known"
                    " everywhere; fill the gaps of the DEM first"
                );
            }
            // node (c, nr - 1 - r): rows from the south
            values[c + (nr - 1 - r)*nc] = scale*v + offset;
            ++k;
        }
        more = in.next(tok);
    }
    if (k != n)
    {
        badFile
        (
            in.line(), "ncols and nrows",
            Foam::name(k) + " values for ncols x nrows = " + Foam::name(nc)
          + " x " + Foam::name(nr) + " = " + Foam::name(n)
        );
    }

    // Nodes at the cell centres; the grid covers its cells
    const scalar x0 = xll + (xCentre ? 0 : 0.5*dx);
    const scalar y0 = yll + (yCentre ? 0 : 0.5*dy);
    const boundBox cover
    (
        point(x0 - 0.5*dx, y0 - 0.5*dy, -VGREAT),
        point(x0 + (nc - 0.5)*dx, y0 + (nr - 0.5)*dy, VGREAT)
    );
    return bedGrid(x0, y0, dx, dy, nc, nr, values, cover);
}


Foam::bedGrid Foam::rasterBed::readPointList
(
    const scalar scale,
    const scalar offset
) const
{
    tokenLines in(file_);
    if (!in.good())
    {
        badFile(0, "file", "cannot be opened");
    }

    DynamicList<scalar> xs, ys, bs;
    DynamicList<label> lines;
    std::vector<std::string> tok;
    while (in.next(tok))
    {
        scalar v[3];
        if (tok.size() != 3)
        {
            badFile
            (
                in.line(), "x y b",
                "expected three numbers, found " + Foam::name(label(tok.size()))
              + " entries"
            );
        }
        for (label c = 0; c < 3; ++c)
        {
            if (!toNumber(tok[c], v[c]))
            {
                badFile
                (
                    in.line(), c == 0 ? "x" : c == 1 ? "y" : "b",
                    "'" + tok[c] + "' is not a number"
                );
            }
        }
        xs.append(v[0]);
        ys.append(v[1]);
        bs.append(scale*v[2] + offset);
        lines.append(in.line());
    }
    if (xs.empty())
    {
        badFile(in.line(), "x y b", "no points");
    }

    // The distinct coordinates (within a tolerance for values written in
    // single precision) must be those of a regular grid
    auto axis = [&](const UList<scalar>& c, const char* name, scalar& c0, scalar& d)
    {
        SortableList<scalar> s(c);
        const scalar extent = s.last() - s.first();
        const scalar tol = 1e-6*max(extent, scalar(1e-12));
        DynamicList<scalar> distinct;
        for (const scalar v : s)
        {
            if (distinct.empty() || v - distinct.last() > tol) distinct.append(v);
        }
        const label n = distinct.size();
        c0 = distinct.first();
        d = n > 1 ? extent/(n - 1) : 1;
        forAll(distinct, i)
        {
            if (mag(distinct[i] - (c0 + i*d)) > 1e-4*d)
            {
                badFile
                (
                    lines[c.find(distinct[i])], name,
                    "the points are not on a regular grid: " + std::string(name)
                  + " = " + Foam::name(distinct[i]) + " among " + Foam::name(n)
                  + " values from " + Foam::name(c0) + " to "
                  + Foam::name(s.last()) + " (spacing " + Foam::name(d) + ")"
                );
            }
        }
        return n;
    };
    scalar x0, y0, dx, dy;
    const label nx = axis(xs, "x", x0, dx);
    const label ny = axis(ys, "y", y0, dy);

    // Every node once
    scalarField values(nx*ny, Zero);
    labelList from(nx*ny, -1);
    forAll(xs, p)
    {
        const label i = nx > 1 ? label(std::round((xs[p] - x0)/dx)) : 0;
        const label j = ny > 1 ? label(std::round((ys[p] - y0)/dy)) : 0;
        const label node = i + j*nx;
        if (from[node] >= 0)
        {
            badFile
            (
                lines[p], "x y b",
                "the point (" + Foam::name(xs[p]) + " " + Foam::name(ys[p])
              + ") is given twice (also on line " + Foam::name(lines[from[node]])
              + ")"
            );
        }
        from[node] = p;
        values[node] = bs[p];
    }
    forAll(from, node)
    {
        if (from[node] < 0)
        {
            const scalar x = x0 + (node % nx)*dx, y = y0 + (node/nx)*dy;
            badFile
            (
                0, "x y b",
                "no point at the grid node (" + Foam::name(x) + " "
              + Foam::name(y) + ") of the " + Foam::name(nx) + " x "
              + Foam::name(ny) + " grid of the points: the bed must be known"
                " on every node"
            );
        }
    }

    const boundBox cover
    (
        point(x0, y0, -VGREAT),
        point(x0 + (nx - 1)*dx, y0 + (ny - 1)*dy, VGREAT)
    );
    return bedGrid(x0, y0, dx, dy, nx, ny, values, cover);
}


// ************************************************************************* //
