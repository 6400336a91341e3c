#include "mortar/core/atomic_files.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace mortar {

namespace {

namespace fs = std::filesystem;

std::string errno_text() { return std::strerror(errno); }

std::string temp_name(const std::string& name, const char* kind) {
  static std::atomic<unsigned> counter{0};
  return "." + name + "." + kind + "." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
}

// Writes `text` to a new file at `path` and flushes it; "" or why not.
std::string write_flushed(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return "cannot create a temporary file there (" + errno_text() + ")";
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = errno_text();
      ::close(fd);
      return "writing failed (" + why + ")";
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const std::string why = errno_text();
    ::close(fd);
    return "flushing to disk failed (" + why + ")";
  }
  if (::close(fd) != 0) return "closing failed (" + errno_text() + ")";
  return "";
}

void sync_dir(const std::string& dir) {
  if (const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace

std::string plain_file_name_problem(const std::string& name) {
  if (name.empty()) return "it is empty";
  if (name == "." || name == "..") return "it names a folder, not a file";
  if (name.find('/') != std::string::npos) return "it holds '/', so it would be written into another folder";
  if (name.find('\\') != std::string::npos) return "it holds '\\'";
  for (char c : name) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) return "it holds a control character";
  }
  if (name.size() > 200) return "it is longer than 200 bytes";
  return "";
}

Status write_files_atomically(const std::string& dir, const std::vector<NamedText>& files) {
  const auto fail = [&](const std::string& name, const std::string& why) {
    return Error(ErrorCode::kUnavailable, (fs::path(dir) / name).string() + ": " + why + "; nothing was written, and the folder is as it was.");
  };
  for (const NamedText& f : files) {
    if (const std::string why = plain_file_name_problem(f.name); !why.empty()) {
      return Error(ErrorCode::kUsage, "'" + f.name + "' cannot be a file name: " + why + ".");
    }
  }
  // Targets that are in the way, found before anything is written.
  for (const NamedText& f : files) {
    const std::string target = (fs::path(dir) / f.name).string();
    struct stat st {};
    if (::lstat(target.c_str(), &st) != 0) continue;
    if (!S_ISREG(st.st_mode)) return fail(f.name, "it exists and is not a regular file");
    // A file without write permission says "keep me" — also to root, whom access() lets through.
    if ((st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0 || ::access(target.c_str(), W_OK) != 0) {
      return fail(f.name, "it exists and is read-only; make it writable or remove it to replace it");
    }
  }
  struct Step {
    std::string target, temp, backup;
    bool renamed = false;
  };
  std::vector<Step> steps;
  const auto clean = [&] {
    for (const Step& s : steps) {
      if (!s.temp.empty()) ::unlink(s.temp.c_str());
      if (!s.backup.empty()) ::unlink(s.backup.c_str());
    }
  };
  for (const NamedText& f : files) {
    Step s;
    s.target = (fs::path(dir) / f.name).string();
    s.temp = (fs::path(dir) / temp_name(f.name, "tmp")).string();
    const std::string why = write_flushed(s.temp, f.text);
    steps.push_back(s);
    if (!why.empty()) {
      clean();
      return fail(f.name, why);
    }
  }
  // Keep the old files under another name (a hard link) until every new one is in place.
  for (Step& s : steps) {
    if (::access(s.target.c_str(), F_OK) != 0) continue;
    const std::string backup = (fs::path(dir) / temp_name(fs::path(s.target).filename().string(), "old")).string();
    if (::link(s.target.c_str(), backup.c_str()) != 0) {
      const std::string why = errno_text();
      clean();
      return fail(fs::path(s.target).filename().string(), "cannot keep the old file while writing (" + why + ")");
    }
    s.backup = backup;
  }
  for (std::size_t i = 0; i < steps.size(); ++i) {
    Step& s = steps[i];
    if (::rename(s.temp.c_str(), s.target.c_str()) != 0) {
      const std::string why = errno_text();
      // Put back what was replaced; remove what is new.
      for (std::size_t k = 0; k < i; ++k) {
        if (!steps[k].backup.empty()) {
          if (::rename(steps[k].backup.c_str(), steps[k].target.c_str()) == 0) steps[k].backup.clear();
        } else {
          ::unlink(steps[k].target.c_str());
        }
      }
      clean();
      sync_dir(dir);
      return fail(fs::path(s.target).filename().string(), "renaming the temporary file failed (" + why + ")");
    }
    s.temp.clear();
    s.renamed = true;
  }
  clean();  // the backups
  sync_dir(dir);
  return Ok{};
}

std::size_t remove_stale_temporaries(const std::string& dir) {
  std::size_t removed = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] != '.') continue;
    // ".NAME.tmp.PID.N" or ".NAME.old.PID.N"
    const auto last = name.rfind('.');
    if (last == std::string::npos || last == 0) continue;
    const auto pid_dot = name.rfind('.', last - 1);
    if (pid_dot == std::string::npos || pid_dot < 5) continue;
    const std::string kind = name.substr(pid_dot - 4, 5);
    if (kind != ".tmp." && kind != ".old.") continue;
    const std::string pid_text = name.substr(pid_dot + 1, last - pid_dot - 1);
    const std::string n_text = name.substr(last + 1);
    if (pid_text.empty() || n_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos ||
        n_text.find_first_not_of("0123456789") != std::string::npos || pid_text.size() > 9) {
      continue;
    }
    const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
    if (pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;  // its writer may still be at work
    if (!e.is_regular_file(ec)) continue;
    if (fs::remove(e.path(), ec)) ++removed;
  }
  return removed;
}

}  // namespace mortar
