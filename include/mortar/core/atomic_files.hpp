#pragma once
// Writing several files that belong together (a KRL .src and its .dat) all or nothing: each is
// written to a temporary in the target folder and flushed to disk; only when every one is
// written are they renamed over the targets, and if a rename fails the ones already renamed are
// put back. On any failure the folder is left as it was: no new file, no temporary, old files
// unchanged. An existing target that is read-only or not a regular file is a failure found
// before anything is written.
#include <string>
#include <vector>

#include "mortar/core/expected.hpp"

namespace mortar {

struct NamedText {
  std::string name;  // a plain file name ("brick_wall.src"): no folder, not "." or ".."
  std::string text;
};

// Writes every file into `dir` (which must exist). Fails with kUnavailable, naming the file and
// the reason, when the folder cannot take them; with kUsage when a name is not a plain file name.
Status write_files_atomically(const std::string& dir, const std::vector<NamedText>& files);

// Why `name` cannot be a file name in a folder ("it holds '/'"), or "" when it can.
std::string plain_file_name_problem(const std::string& name);

// Removes temporaries that write_files_atomically (and session saving) left in `dir` when a
// process was killed while writing: ".NAME.tmp.PID.N" whose process PID is gone. Returns how many.
std::size_t remove_stale_temporaries(const std::string& dir);

}  // namespace mortar
