#include "caseTable.H"

void Foam::caseTable::open(const Time& runTime, const fileName& folder, const word& file)
{
    open_ = true;
    if (!Pstream::master()) return;
    const fileName dir(runTime.globalPath()/"postProcessing"/folder);
    mkDir(dir);
    os_.reset(new OFstream(dir/file));
    os_().precision(10);
}
