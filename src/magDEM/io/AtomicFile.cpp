#include "magDEM/io/AtomicFile.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

namespace magDEM {

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& path)
{
    throw std::runtime_error("cannot " + what + " '" + path + "': " + std::strerror(errno));
}

void syncPath(const std::string& path)
{
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) fail("open", path);
    const bool synced = ::fsync(fd) == 0;
    ::close(fd);
    if (!synced) fail("flush to disk", path);
}

void writeAll(int fd, const std::string& content, const std::string& path)
{
    for (std::size_t done = 0; done < content.size();) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) fail("write", path);
        done += static_cast<std::size_t>(n);
    }
}

} // namespace

void writeFileAtomically(const std::string& path, const std::string& content)
{
    const std::string temporary = path + ".tmp";
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) fail("write", temporary);
    try {
        writeAll(fd, content, temporary);
        if (::fsync(fd) != 0) fail("flush to disk", temporary);
    } catch (...) {
        ::close(fd);
        throw;
    }
    if (::close(fd) != 0) fail("close", temporary);
    if (std::rename(temporary.c_str(), path.c_str()) != 0)
        fail("rename to '" + path + "'", temporary);
    const std::string directory = std::filesystem::path(path).parent_path().string();
    syncPath(directory.empty() ? "." : directory);
}

void syncFiles(const std::string& directory)
{
    namespace fs = std::filesystem;
    for (const auto& entry : fs::recursive_directory_iterator(directory))
        if (entry.is_regular_file() || entry.is_directory()) syncPath(entry.path().string());
    syncPath(directory);
}

} // namespace magDEM
