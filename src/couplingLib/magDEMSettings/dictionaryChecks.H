/*---------------------------------------------------------------------------*\
Description
    Reading entries with a range check. On a missing or out-of-range entry
    the error names the dictionary, the entry and the expected range, in
    OpenFOAM's FatalIOError style (file and line of the dictionary).

SourceFiles
    dictionaryChecks.C

\*---------------------------------------------------------------------------*/

#ifndef dictionaryChecks_H
#define dictionaryChecks_H

#include "dictionary.H"
#include "wordList.H"

namespace Foam
{
namespace magDEMInput
{

//- Required scalar in [lo, hi]
scalar checkedScalar(const dictionary& dict, const word& key, scalar lo, scalar hi);

//- Optional scalar in [lo, hi], default when absent
scalar checkedScalar
(
    const dictionary& dict, const word& key, scalar lo, scalar hi, scalar deflt
);

//- Optional integer in [lo, hi]
label checkedLabel(const dictionary& dict, const word& key, label lo, label hi, label deflt);

//- Optional word among the valid ones
word checkedWord
(
    const dictionary& dict, const word& key, const wordList& valid, const word& deflt
);

//- Sub-dictionary, or an empty one when absent (all entries default)
dictionary optionalDict(const dictionary& dict, const word& key);

//- Every entry of dict is one of valid: otherwise a fatal error naming the
//  entry and the dictionary, the closest valid one when it is a likely
//  misspelling (edit distance at most 2, or a third of its length), and
//  every valid entry; nothing is silently left at its default
void checkKnownEntries(const dictionary& dict, const wordList& valid);

//- A word entry that is not in valid: fatal error listing the valid ones
void unknownName
(
    const dictionary& dict, const word& key, const word& given, const wordList& valid
);

//- A value outside the plausible range [lo, hi] of magnetic filtration
//  (doc/userGuide/magDEMProperties.md, "Plausibility"): a warning naming
//  the entry and the value, likely a unit slip; the run goes on
void warnImplausible
(
    const dictionary& dict, const word& key, scalar value, scalar lo, scalar hi, const char* unit
);

//- An entry given in its old place: a fatal error naming the dictionary,
//  the entry, its value and the one place that sets it now
void refuseMovedEntry(const dictionary& dict, const word& key, const string& newPlace);

} // End namespace magDEMInput
} // End namespace Foam

#endif
