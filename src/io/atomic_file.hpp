// Outputs are written atomically: to a temporary file beside the target, then renamed over it, so a
// reader never sees half a file and an interrupted run leaves the previous version intact.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace lab2road {

// Writes `content` to `path`: a regular file (or none yet) through a temporary `.NAME.lab2road-tmp.PID`
// beside it, written, flushed, fsync'ed and renamed over it (the directory fsync'ed too); a symbolic
// link is followed (the file it names is replaced, the link kept). A device or fifo is written
// directly (never replaced by a regular file); a directory is an error. Every error (a full disk, a
// file-size limit, no permission) throws std::runtime_error naming the file and the system's reason,
// and leaves no temporary file behind.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// The temporary name write_file_atomically uses for `path` in process `pid`.
std::filesystem::path atomic_temporary_path(const std::filesystem::path& path, long pid);

// Removes the temporaries of write_file_atomically in `dir` whose process is not alive (a run killed
// with SIGKILL mid-write); returns how many. Best effort: an unreadable directory removes nothing.
// Assumes one host writes a directory at a time (a PID is only checked on this host).
std::size_t remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace lab2road
