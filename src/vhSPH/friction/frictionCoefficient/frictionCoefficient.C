/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "frictionCoefficient.H"
#include "sphDictionaryChecks.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frictionCoefficient::frictionCoefficient
(
    const dictionary& dict,
    const word& key,
    const label dim,
    const boundBox& domain,
    const scalar lowest,
    const bool strict
)
:
    name_(key),
    uniform_(0),
    raster_(),
    minNode_(0),
    maxNode_(0)
{
    const std::string expected =
        std::string(strict ? "a number > " : "a number >= ")
      + Foam::name(lowest).c_str();

    if (!dict.found(key, keyType::LITERAL))
    {
        sphDict::badValue
        (
            dict, key,
            expected + ", or a raster { type raster; file ...; }", "(missing)"
        );
    }
    if (!dict.isDict(key))
    {
        uniform_ =
            strict
          ? sphDict::getPositive(dict, key)
          : sphDict::getNonNegative(dict, key);
        return;
    }

    // A raster, read as the bed's
    const dictionary& rd = sphDict::subDict(dict, key);
    sphDict::getChoice(rd, "type", {"raster"});
    raster_.reset(new rasterBed(rd, dim, domain));
    minNode_ = raster_->grid().minValue();
    maxNode_ = raster_->grid().maxValue();
    if (!std::isfinite(minNode_) || minNode_ < lowest || (strict && minNode_ == lowest))
    {
        FatalIOErrorInFunction(rd)
            << "Entry '" << key << "' of " << dict.name() << ": the raster "
            << raster_->file() << " has a node value " << minNode_
            << " where " << key << " must be " << expected.c_str()
            << " everywhere (values in [" << minNode_ << ", " << maxNode_
            << "], after scale and offset)" << nl << exit(FatalIOError);
    }

    // The raster covers the domain in the directions of motion
    const boundBox cov(raster_->coverage());
    for (direction k = 0; k < min(dim, label(2)); ++k)
    {
        const scalar tol =
            1e-9*max(mag(domain.max()[k] - domain.min()[k]), scalar(1));
        if
        (
            domain.min()[k] < cov.min()[k] - tol
         || domain.max()[k] > cov.max()[k] + tol
        )
        {
            FatalIOErrorInFunction(rd)
                << "Entry '" << key << "' of " << dict.name() << ": the"
                << " raster " << raster_->file() << " does not cover the"
                << " domain: it is given for " << (k == 0 ? "x" : "y")
                << " in [" << cov.min()[k] << ", " << cov.max()[k] << "],"
                << " the background mesh spans [" << domain.min()[k] << ", "
                << domain.max()[k] << "]" << nl << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::frictionCoefficient::values
(
    const UList<point>& x,
    const label n,
    UList<scalar>& c
) const
{
    if (!field())
    {
        for (label i = 0; i < n; ++i) c[i] = uniform_;
        return;
    }
    raster_->values(x, n, c);
    const scalar lo = minNode_, hi = maxNode_;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        c[i] = min(max(c[i], lo), hi);
    }
}


Foam::string Foam::frictionCoefficient::description() const
{
    OStringStream os;
    if (field())
    {
        os  << name_ << " from the " << raster_->describe(name_).c_str();
    }
    else
    {
        os  << name_ << " " << uniform_;
    }
    return os.str();
}


// ************************************************************************* //
