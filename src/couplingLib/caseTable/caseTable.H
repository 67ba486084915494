/*---------------------------------------------------------------------------*\
Description
    A table of the case, <case>/postProcessing/<folder>/<file>: in a parallel
    run only the master processor writes it (every processor holds the same
    particles, doc/ARCHITECTURE.md "Parallel runs"); the others' rows go
    nowhere.

    Crash-safe rows: the values of a row gather in memory and every
    complete row (up to its newline) goes to the file in one write call, so
    a killed run leaves no half row; flush() puts the rows on the disk
    (fsync), called at write times. A restart writes a new table under its
    own start time, whose rows supersede the older table's from then on
    (tutorials/tools/postProcessingTables.py).

    Provenance: every table begins with the comment lines
        # magFiltFoam revision <revision of the source>
        # settings <the resolved settings of the run on one line>
    given once per run by setProvenance (magDEMCloud); the rows wait in
    memory until then. A table of an application without a scene
    (postProcess -func cakeAnalysis) records the settings as unknown.

SourceFiles
    caseTable.C

\*---------------------------------------------------------------------------*/

#ifndef caseTable_H
#define caseTable_H

#include "OStringStream.H"
#include "Time.H"

namespace Foam
{

class caseTable
{
    int fd_ = -1;               // the file (master processor only)
    fileName path_;
    OStringStream pending_;     // the row being written
    bool open_ = false;
    bool headed_ = false;       // the provenance lines written

    //- The provenance lines of the run; empty until given
    static std::string provenance_;

    //- Write text whole to the file
    void writeText(const std::string& text);

    //- Write the complete rows of pending_ in one call, once the
    //  provenance lines are written
    void writeCompleteRows();

public:

    //- The provenance lines of every table of the run
    static void setProvenance(const word& revision, const std::string& settings);

    caseTable() = default;
    caseTable(const caseTable&) = delete;
    caseTable& operator=(const caseTable&) = delete;
    ~caseTable();

    //- Open (truncate) <case>/postProcessing/<folder>/<file>, 10 digits
    void open(const Time& runTime, const fileName& folder, const word& file);

    bool isOpen() const { return open_; }

    template<class Type>
    caseTable& operator<<(const Type& value)
    {
        if (fd_ < 0) return *this;
        pending_ << value;
        writeCompleteRows();
        return *this;
    }

    //- Manipulators: nl is a character, endl and flush are these
    caseTable& operator<<(Ostream& (*manipulator)(Ostream&))
    {
        if (fd_ < 0) return *this;
        manipulator(pending_);
        writeCompleteRows();
        return *this;
    }

    //- The rows written so far onto the disk
    void flush();
};

} // End namespace Foam

#endif
