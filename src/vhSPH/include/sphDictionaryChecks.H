/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)

Namespace
    Foam::sphDict

Description
    Reading dictionary entries with the checks a new user needs: a value
    that must be positive (or in a range) gives a FatalIOError naming the
    file, the entry, what was expected and what was found; an entry that is
    not known (a misspelt keyword) is fatal too, with the closest known
    keyword suggested.

SourceFiles
    sphDictionaryChecks.C

\*---------------------------------------------------------------------------*/

#ifndef vhSPH_sphDictionaryChecks_H
#define vhSPH_sphDictionaryChecks_H

#include "dictionary.H"
#include "wordList.H"
#include "vector.H"
#include "Enum.H"
#include "fileName.H"
#include "error.H"
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sphDict
{

//- The sub-dictionary key of dict; FatalIOError if missing or not a
//- dictionary
const dictionary& subDict(const dictionary& dict, const word& key);

//- FatalIOError for every entry of dict not in allowed, suggesting the
//- closest allowed keyword
void checkKeywords(const dictionary& dict, const wordList& allowed);

//- FatalIOError: entry key of dict should be 'expected' but is value
void badValue
(
    const dictionary& dict,
    const word& key,
    const string& expected,
    const string& value
);

//- A scalar > 0
scalar getPositive(const dictionary& dict, const word& key);

//- A scalar > 0, or the default
scalar getPositiveOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt
);

//- A scalar >= 0
scalar getNonNegative(const dictionary& dict, const word& key);

//- A scalar >= 0, or the default
scalar getNonNegativeOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt
);

//- A scalar in [lo, hi], or the default
scalar getInRangeOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar lo,
    const scalar hi
);

//- A label in [lo, hi]
label getLabelInRange
(
    const dictionary& dict,
    const word& key,
    const label lo,
    const label hi
);

//- A label in [lo, hi], or the default
label getLabelInRangeOrDefault
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label lo,
    const label hi
);

//- A word among the allowed ones
word getChoice
(
    const dictionary& dict,
    const word& key,
    const wordList& allowed
);

//- A word among the allowed ones, or the default
word getChoiceOrDefault
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const wordList& allowed
);

//- One of the names of an Enum, or the default
template<class EnumType>
EnumType getEnumOrDefault
(
    const dictionary& dict,
    const word& key,
    const Enum<EnumType>& names,
    const EnumType deflt
)
{
    return names.get
    (
        getChoiceOrDefault(dict, key, names.get(deflt), wordList(names.names()))
    );
}

//- A vector of non-zero length, normalised
vector getDirection(const dictionary& dict, const word& key);

//- The words separated by spaces (for the lists of a message)
string joinWords(const wordList& words);

//- FatalIOError for a reader of OpenFOAM's (a Function1, a surface reader)
//- that failed on entry key of dict: names the entry, what it is for (e.g.
//- "open boundary 'in'"; may be empty), the file read (may be empty) and
//- the reader's message
[[noreturn]] void readerFailed
(
    const dictionary& dict,
    const word& key,
    const std::string& what,
    const fileName& file,
    std::string message
);

//- What read() returns (it calls one of OpenFOAM's readers for entry key
//- of dict): the readers say what is wrong, but not in which entry nor,
//- often, in which file; their error is fatal again with both
//- (readerFailed)
template<class Read>
auto readWithContext
(
    const dictionary& dict,
    const word& key,
    const std::string& what,
    const fileName& file,
    const Read& read
) -> decltype(read())
{
    const bool prevIO = FatalIOError.throwExceptions(true);
    const bool prev = FatalError.throwExceptions(true);
    std::string message;
    try
    {
        auto result = read();
        FatalIOError.throwExceptions(prevIO);
        FatalError.throwExceptions(prev);
        return result;
    }
    catch (const Foam::IOerror& err)
    {
        message = err.message();
        const fileName where(err.ioFileName());
        if (where.size() && where != "unknown" && where != file)
        {
            message += " (" + where + ")";
        }
    }
    catch (const Foam::error& err)
    {
        message = err.message();
    }
    FatalIOError.throwExceptions(prevIO);
    FatalError.throwExceptions(prev);
    readerFailed(dict, key, what, file, message);
}

} // End namespace sphDict
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
