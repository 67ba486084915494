#include "caseTable.H"
#include "revision.H"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

std::string Foam::caseTable::provenance_;


void Foam::caseTable::setProvenance(const word& revision, const std::string& settings)
{
    provenance_ = "# magFiltFoam revision " + revision + "\n# settings " + settings + "\n";
}


Foam::caseTable::~caseTable()
{
    if (fd_ < 0) return;
    if (!headed_)
    {
        // a run that never gave its settings: its rows are kept all the same
        if (provenance_.empty()) setProvenance(magFiltFoamRevision(), "unknown");
        writeCompleteRows();
    }
    ::close(fd_);
}


void Foam::caseTable::open(const Time& runTime, const fileName& folder, const word& file)
{
    open_ = true;
    if (!Pstream::master()) return;
    const fileName dir(runTime.globalPath()/"postProcessing"/folder);
    mkDir(dir);
    path_ = dir/file;
    if (fd_ >= 0) ::close(fd_);
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND, 0644);
    if (fd_ < 0)
    {
        FatalErrorInFunction
            << "cannot write " << path_ << ": " << std::strerror(errno) << exit(FatalError);
    }
    pending_.precision(10);
    headed_ = false;
}


void Foam::caseTable::writeText(const std::string& text)
{
    for (std::string::size_type done = 0; done < text.size();)
    {
        const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0)
        {
            FatalErrorInFunction
                << "cannot write " << path_ << ": " << std::strerror(errno) << exit(FatalError);
        }
        done += n;
    }
}


void Foam::caseTable::writeCompleteRows()
{
    if (provenance_.empty()) return;
    const std::string text(pending_.str());
    const std::string::size_type end = text.rfind('\n');
    if (end == std::string::npos) return;
    writeText((headed_ ? "" : provenance_) + text.substr(0, end + 1));
    headed_ = true;
    pending_.reset();
    pending_.stdStream() << text.substr(end + 1);
}


void Foam::caseTable::flush()
{
    if (fd_ >= 0 && ::fsync(fd_) != 0)
    {
        FatalErrorInFunction
            << "cannot flush " << path_ << " to disk: " << std::strerror(errno)
            << exit(FatalError);
    }
}
