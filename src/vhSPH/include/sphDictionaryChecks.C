/*---------------------------------------------------------------------------*\
  vhSPHFoam: variable-h Hamiltonian SPH for OpenFOAM
  Copyright (C) 2026 vhSPHFoam developers
  License: GNU General Public License v3 or later (see COPYING)
\*---------------------------------------------------------------------------*/

#include "sphDictionaryChecks.H"
#include "vector.H"
#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Edit distance, for suggestions
Foam::label editDistance(const std::string& a, const std::string& b)
{
    std::vector<Foam::label> prev(b.size() + 1), cur(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (size_t i = 1; i <= a.size(); ++i)
    {
        cur[0] = i;
        for (size_t j = 1; j <= b.size(); ++j)
        {
            const Foam::label sub =
                prev[j - 1] + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1);
            cur[j] = std::min(std::min(prev[j] + 1, cur[j - 1] + 1), sub);
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}


Foam::string entryText(const Foam::dictionary& dict, const Foam::word& key)
{
    const Foam::entry* ePtr = dict.findEntry(key, Foam::keyType::LITERAL);
    if (!ePtr)
    {
        return "(missing)";
    }
    Foam::OStringStream os;
    if (ePtr->isDict())
    {
        os << "a dictionary";
    }
    else
    {
        const Foam::ITstream& is = ePtr->stream();
        forAll(is, i)
        {
            if (i) os << ' ';
            os << is[i];
        }
    }
    return os.str();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

const Foam::dictionary& Foam::sphDict::subDict
(
    const dictionary& dict,
    const word& key
)
{
    const entry* ePtr = dict.findEntry(key, keyType::LITERAL);
    if (!ePtr)
    {
        FatalIOErrorInFunction(dict)
            << "Missing sub-dictionary '" << key << "' in "
            << dict.name() << nl
            << exit(FatalIOError);
    }
    if (!ePtr->isDict())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name()
            << " should be a dictionary { ... }, not '"
            << entryText(dict, key) << "'" << nl
            << exit(FatalIOError);
    }
    return ePtr->dict();
}


void Foam::sphDict::checkKeywords
(
    const dictionary& dict,
    const wordList& allowed
)
{
    for (const entry& e : dict)
    {
        const word key(e.keyword());
        if (allowed.found(key))
        {
            continue;
        }

        word closest;
        label best = labelMax;
        for (const word& w : allowed)
        {
            const label dist = editDistance(key, w);
            if (dist < best)
            {
                best = dist;
                closest = w;
            }
        }

        FatalIOError
        (
            "sphDict::checkKeywords", __FILE__, __LINE__, dict
        )   << "Unknown entry '" << key << "' in " << dict.name() << nl;
        if (best <= max(label(2), label(key.size()/3)))
        {
            FatalIOError<< "    Did you mean '" << closest << "'?" << nl;
        }
        FatalIOError
            << "    Known entries: " << joinWords(allowed) << nl
            << exit(FatalIOError);
    }
}


void Foam::sphDict::badValue
(
    const dictionary& dict,
    const word& key,
    const string& expected,
    const string& value
)
{
    FatalIOError
    (
        "sphDict", __FILE__, __LINE__, dict
    )   << "Entry '" << key << "' in " << dict.name()
        << " should be " << expected.c_str() << ", not " << value.c_str() << nl
        << exit(FatalIOError);
}


Foam::scalar Foam::sphDict::getPositive(const dictionary& dict, const word& key)
{
    const scalar value = dict.get<scalar>(key);
    if (!(value > 0) || !std::isfinite(value))
    {
        badValue(dict, key, "a positive number", entryText(dict, key));
    }
    return value;
}


Foam::scalar Foam::sphDict::getPositiveOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    return getPositive(dict, key);
}


Foam::scalar Foam::sphDict::getNonNegative(const dictionary& dict, const word& key)
{
    const scalar value = dict.get<scalar>(key);
    if (!(value >= 0) || !std::isfinite(value))
    {
        badValue(dict, key, "a number >= 0", entryText(dict, key));
    }
    return value;
}


Foam::scalar Foam::sphDict::getNonNegativeOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt
)
{
    const scalar value = dict.getOrDefault<scalar>(key, deflt);
    if (!(value >= 0) || !std::isfinite(value))
    {
        badValue(dict, key, "a number >= 0", entryText(dict, key));
    }
    return value;
}


Foam::scalar Foam::sphDict::getInRangeOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar lo,
    const scalar hi
)
{
    const scalar value = dict.getOrDefault<scalar>(key, deflt);
    if (!(value >= lo && value <= hi))
    {
        OStringStream os;
        os << "a number in [" << lo << ", " << hi << "]";
        badValue(dict, key, os.str(), entryText(dict, key));
    }
    return value;
}


Foam::label Foam::sphDict::getLabelInRange
(
    const dictionary& dict,
    const word& key,
    const label lo,
    const label hi
)
{
    const label value = dict.get<label>(key);
    if (value < lo || value > hi)
    {
        OStringStream os;
        os << "an integer in [" << lo << ", " << hi << "]";
        badValue(dict, key, os.str(), entryText(dict, key));
    }
    return value;
}


Foam::label Foam::sphDict::getLabelInRangeOrDefault
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label lo,
    const label hi
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    return getLabelInRange(dict, key, lo, hi);
}


Foam::word Foam::sphDict::getChoice
(
    const dictionary& dict,
    const word& key,
    const wordList& allowed
)
{
    const word value = dict.get<word>(key);
    if (!allowed.found(value))
    {
        badValue(dict, key, "one of: " + joinWords(allowed), value);
    }
    return value;
}


Foam::word Foam::sphDict::getChoiceOrDefault
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const wordList& allowed
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    return getChoice(dict, key, allowed);
}


Foam::vector Foam::sphDict::getDirection(const dictionary& dict, const word& key)
{
    const vector v = dict.get<vector>(key);
    const scalar len = mag(v);
    if (!(len > SMALL) || !std::isfinite(len))
    {
        badValue(dict, key, "a vector of non-zero length", entryText(dict, key));
    }
    return v/len;
}


Foam::string Foam::sphDict::joinWords(const wordList& words)
{
    string s;
    forAll(words, i)
    {
        if (i) s += ' ';
        s += words[i];
    }
    return s;
}


void Foam::sphDict::readerFailed
(
    const dictionary& dict,
    const word& key,
    const std::string& what,
    const fileName& file,
    std::string message
)
{
    for (char& ch : message)
    {
        if (ch == '\n') ch = ' ';
    }
    FatalIOErrorInFunction(dict)
        << "Entry '" << key << "'";
    if (what.size())
    {
        FatalIOError << " of " << what.c_str();
    }
    FatalIOError << " in " << dict.name();
    if (file.size())
    {
        FatalIOError << " (file " << file << ")";
    }
    FatalIOError << ": " << message.c_str() << nl << exit(FatalIOError);
    std::abort();   // (exit above does not return)
}


// ************************************************************************* //
