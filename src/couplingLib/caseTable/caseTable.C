#include "caseTable.H"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

Foam::caseTable::~caseTable()
{
    if (fd_ >= 0) ::close(fd_);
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
}


void Foam::caseTable::writeCompleteRows()
{
    const std::string text(pending_.str());
    const std::string::size_type end = text.rfind('\n');
    if (end == std::string::npos) return;
    for (std::string::size_type done = 0; done <= end;)
    {
        const ssize_t n = ::write(fd_, text.data() + done, end + 1 - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0)
        {
            FatalErrorInFunction
                << "cannot write " << path_ << ": " << std::strerror(errno) << exit(FatalError);
        }
        done += n;
    }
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
