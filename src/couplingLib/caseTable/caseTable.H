/*---------------------------------------------------------------------------*\
Description
    A table of the case, <case>/postProcessing/<folder>/<file>: in a parallel
    run only the master processor writes it (every processor holds the same
    particles, doc/ARCHITECTURE.md "Parallel runs"); the others' rows go
    nowhere.

SourceFiles
    caseTable.C

\*---------------------------------------------------------------------------*/

#ifndef caseTable_H
#define caseTable_H

#include "OFstream.H"
#include "Time.H"

namespace Foam
{

class caseTable
{
    autoPtr<OFstream> os_;
    bool open_ = false;

public:

    //- Open (truncate) <case>/postProcessing/<folder>/<file>, 10 digits
    void open(const Time& runTime, const fileName& folder, const word& file);

    bool isOpen() const { return open_; }

    template<class Type>
    caseTable& operator<<(const Type& value)
    {
        if (os_.valid()) os_() << value;
        return *this;
    }

    //- Manipulators: nl is a character, endl and flush are these
    caseTable& operator<<(Ostream& (*manipulator)(Ostream&))
    {
        if (os_.valid()) manipulator(os_());
        return *this;
    }

    void flush() { if (os_.valid()) os_().flush(); }
};

} // End namespace Foam

#endif
