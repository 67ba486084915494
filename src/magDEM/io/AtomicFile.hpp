// magDEM: files that a crash never leaves half written.
//
// writeFileAtomically writes the content to <path>.tmp in the same
// directory, flushes it to the disk (fsync), renames it over <path> and
// flushes the directory: a reader finds either the old file or the whole
// new one, also after a kill or a power cut. syncFiles flushes every file
// under a directory (e.g. a time directory written by others) before a
// marker of its completeness is written.
#pragma once

#include <string>

namespace magDEM {

// Throws std::runtime_error naming the file on any failure.
void writeFileAtomically(const std::string& path, const std::string& content);

// fsync of every regular file and directory under `directory` (and itself).
void syncFiles(const std::string& directory);

} // namespace magDEM
