#include "dictionaryChecks.H"

#include <algorithm>
#include <string>
#include <vector>
#include "FlatOutput.H"
#include "OStringStream.H"

namespace
{

void outOfRange
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    Foam::scalar value,
    Foam::scalar lo,
    Foam::scalar hi
)
{
    using namespace Foam;
    FatalIOErrorInFunction(dict)
        << "Entry '" << key << "' of dictionary " << dict.name()
        << " is " << value << "; expected a value in [" << lo << ", " << hi
        << "]" << nl << exit(FatalIOError);
}

} // End anonymous namespace


Foam::scalar Foam::magDEMInput::checkedScalar
(
    const dictionary& dict,
    const word& key,
    scalar lo,
    scalar hi
)
{
    if (!dict.found(key))
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry '" << key << "' in dictionary " << dict.name()
            << "; expected a value in [" << lo << ", " << hi << "]" << nl
            << exit(FatalIOError);
    }
    const scalar value = dict.get<scalar>(key);
    if (!(value >= lo && value <= hi))
    {
        outOfRange(dict, key, value, lo, hi);
    }
    return value;
}


Foam::scalar Foam::magDEMInput::checkedScalar
(
    const dictionary& dict,
    const word& key,
    scalar lo,
    scalar hi,
    scalar deflt
)
{
    return dict.found(key) ? checkedScalar(dict, key, lo, hi) : deflt;
}


Foam::label Foam::magDEMInput::checkedLabel
(
    const dictionary& dict,
    const word& key,
    label lo,
    label hi,
    label deflt
)
{
    const label value = dict.getOrDefault<label>(key, deflt);
    if (value < lo || value > hi)
    {
        outOfRange(dict, key, value, lo, hi);
    }
    return value;
}


Foam::word Foam::magDEMInput::checkedWord
(
    const dictionary& dict,
    const word& key,
    const wordList& valid,
    const word& deflt
)
{
    const word value = dict.getOrDefault<word>(key, deflt);
    if (!valid.found(value))
    {
        unknownName(dict, key, value, valid);
    }
    return value;
}


Foam::dictionary Foam::magDEMInput::optionalDict
(
    const dictionary& dict,
    const word& key
)
{
    return dict.subOrEmptyDict(key);
}


namespace
{

// Levenshtein distance of two words.
Foam::label editDistance(const Foam::word& a, const Foam::word& b)
{
    std::vector<Foam::label> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        Foam::label diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const Foam::label above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = above;
        }
    }
    return row[b.size()];
}

// " (did you mean 'x'?)" for the closest valid entry within reach, else "".
std::string suggestion(const Foam::word& given, const Foam::wordList& valid)
{
    const Foam::label reach = std::max<Foam::label>(2, given.size()/3);
    Foam::label best = reach + 1;
    std::string closest;
    for (const Foam::word& candidate : valid)
    {
        const Foam::label distance = editDistance(given, candidate);
        if (distance < best) { best = distance; closest = candidate; }
    }
    return closest.empty() ? "" : " (did you mean '" + closest + "'?)";
}

} // End anonymous namespace


void Foam::magDEMInput::checkKnownEntries(const dictionary& dict, const wordList& valid)
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (valid.found(key)) continue;
        FatalIOErrorInFunction(dict)
            << "Unknown entry '" << key << "' in dictionary " << dict.name()
            << suggestion(key, valid).c_str() << nl << "Valid entries: " << flatOutput(valid)
            << nl << exit(FatalIOError);
    }
}


void Foam::magDEMInput::unknownName
(
    const dictionary& dict,
    const word& key,
    const word& given,
    const wordList& valid
)
{
    FatalIOErrorInFunction(dict)
        << "Unknown " << key << " '" << given << "' in dictionary "
        << dict.name() << nl << "Valid " << key << " names: "
        << flatOutput(valid) << nl << exit(FatalIOError);
}


void Foam::magDEMInput::warnImplausible
(
    const dictionary& dict,
    const word& key,
    scalar value,
    scalar lo,
    scalar hi,
    const char* unit
)
{
    if (value >= lo && value <= hi) return;
    WarningInFunction
        << "Entry '" << key << "' of dictionary " << dict.name() << " is " << value << ' '
        << unit << ", outside the plausible range [" << lo << ", " << hi << "] " << unit
        << " of magnetic filtration: check its unit (SI). The run goes on." << endl;
}


void Foam::magDEMInput::refuseMovedEntry
(
    const dictionary& dict,
    const word& key,
    const string& newPlace
)
{
    if (!dict.found(key)) return;
    OStringStream value;
    const ITstream& tokens = dict.lookup(key);
    forAll(tokens, i)
    {
        value << (i ? " " : "") << tokens[i];
    }
    FatalIOErrorInFunction(dict)
        << "Entry '" << key << "' of dictionary " << dict.name() << " (" << value.str().c_str()
        << ") is no longer read there: it is set in " << newPlace.c_str()
        << " only; remove it and give its value there" << nl << exit(FatalIOError);
}
