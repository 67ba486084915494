#include "dictionaryChecks.H"
#include "FlatOutput.H"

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
