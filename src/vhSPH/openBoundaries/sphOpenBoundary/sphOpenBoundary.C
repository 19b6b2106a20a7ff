/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphOpenBoundary.H"
#include "sphDictionaryChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sphOpenBoundary, 0);
    defineRunTimeSelectionTable(sphOpenBoundary, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphOpenBoundary::sphOpenBoundary
(
    const word& name,
    const dictionary& dict,
    const label index,
    const label dim
)
:
    name_(name),
    dict_(dict),
    index_(index),
    dim_(dim),
    start_(Zero),
    end_(Zero),
    tangent_(Zero),
    length_(0),
    normal_(Zero)
{
    if (dim_ > 2)
    {
        FatalIOErrorInFunction(dict_)
            << "Open boundary '" << name_ << "' in " << dict_.name()
            << ": open boundaries are for 1-D and 2-D cases (a point or a"
            << " line segment); this case is " << dim_ << "-D"
            << nl << exit(FatalIOError);
    }
    vector direction(Zero);
    if (dim_ == 1)
    {
        start_ = dict_.get<point>("point");
        start_.y() = start_.z() = 0;
        end_ = start_;
        direction = dict_.get<vector>("flowDirection");
        const scalar dx = direction.x();
        if (dx == 0)
        {
            sphDict::badValue
            (
                dict_, "flowDirection", "a direction with an x component",
                "no x component"
            );
        }
        normal_ = vector(dx > 0 ? 1 : -1, 0, 0);
    }
    else
    {
        start_ = dict_.get<point>("start");
        end_ = dict_.get<point>("end");
        start_.z() = end_.z() = 0;
        direction = dict_.get<vector>("flowDirection");
        direction.z() = 0;
        length_ = mag(end_ - start_);
        if (!(length_ > SMALL*max(mag(start_), scalar(1))))
        {
            FatalIOErrorInFunction(dict_)
                << "Entries 'start' and 'end' of open boundary '" << name_
                << "' in " << dict_.name() << ": the segment has zero length"
                << " (start " << start_ << ", end " << end_ << ")"
                << nl << exit(FatalIOError);
        }
        tangent_ = (end_ - start_)/length_;
        normal_ = vector(tangent_.y(), -tangent_.x(), 0);
        const scalar dn = direction & normal_;
        if (!(mag(dn) > 1e-6*mag(direction)) || mag(direction) == 0)
        {
            sphDict::badValue
            (
                dict_, "flowDirection", "a direction across the segment",
                "one along it (or zero)"
            );
        }
        if (dn < 0)
        {
            normal_ = -normal_;
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::sphOpenBoundary::keywords() const
{
    if (dim_ == 1)
    {
        return wordList({"type", "point", "flowDirection"});
    }
    return wordList({"type", "start", "end", "flowDirection"});
}


void Foam::sphOpenBoundary::check
(
    const boundBox& mesh,
    const scalar startTime,
    const scalar endTime
) const
{
    sphDict::checkKeywords(dict_, keywords());
    for (label e = 0; e < 2; ++e)
    {
        const point& p = e == 0 ? start_ : end_;
        bool inside = true;
        for (label k = 0; k < dim_; ++k)
        {
            inside = inside && p[k] >= mesh.min()[k] && p[k] <= mesh.max()[k];
        }
        if (!inside)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry '" << word(dim_ == 1 ? "point" : (e == 0 ? "start" : "end"))
                << "' of open boundary '" << name_ << "' in " << dict_.name()
                << ": " << p << " is outside the mesh (bounds "
                << mesh << "); the boundary must be inside the domain"
                << nl << exit(FatalIOError);
        }
    }
}


// ************************************************************************* //
