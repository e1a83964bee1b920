#include "util/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "util/errors.hpp"

namespace agvroute {

namespace fs = std::filesystem;

namespace {

std::string& last_json_file() {
  static std::string path;
  return path;
}

std::string errno_text(int error) { return std::strerror(error); }

mode_t current_umask() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return mask;
}

// What kind of thing is at `path`, without following a final symbolic link; "" when nothing.
std::string kind_at(const fs::path& path, struct stat& st) {
  if (::lstat(path.c_str(), &st) != 0) return "";
  if (S_ISREG(st.st_mode)) return "file";
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISLNK(st.st_mode)) return "a symbolic link";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "a device";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a regular file";
}

// The nearest existing folder at or above `dir` must be a writable directory.
void check_writable_ancestor(const fs::path& shown, fs::path dir) {
  if (dir.empty()) dir = ".";
  while (true) {
    struct stat st {};
    if (::stat(dir.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) fail_input(shown.string(), "cannot write: " + dir.string() + " is not a directory");
      if (::access(dir.c_str(), W_OK | X_OK) != 0)
        fail_input(shown.string(), "cannot write: " + dir.string() + ": " + errno_text(errno));
      return;
    }
    if (errno != ENOENT && errno != ENOTDIR)
      fail_input(shown.string(), "cannot write: " + dir.string() + ": " + errno_text(errno));
    if (!dir.has_parent_path() || dir.parent_path() == dir) return;
    dir = dir.parent_path();
  }
}

// Folders made for an output, removed again (deepest first) unless kept.
class MadeFolders {
 public:
  void make(const fs::path& shown, const fs::path& dir) {
    if (dir.empty()) return;
    std::vector<fs::path> missing;
    for (fs::path d = dir; !d.empty() && !fs::exists(d); d = d.parent_path()) {
      missing.push_back(d);
      if (!d.has_parent_path() || d.parent_path() == d) break;
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
      if (::mkdir(it->c_str(), 0777) != 0 && errno != EEXIST)
        fail_input(shown.string(), "cannot create folder " + it->string() + ": " + errno_text(errno));
      made_.push_back(*it);
    }
  }
  void keep() { made_.clear(); }
  ~MadeFolders() {
    for (auto it = made_.rbegin(); it != made_.rend(); ++it) ::rmdir(it->c_str());
  }

 private:
  std::vector<fs::path> made_;
};

// Writes `text` to a new temporary file in `folder`; returns its path. InputError naming
// `shown` on failure (nothing left behind).
fs::path write_temporary(const fs::path& shown, const fs::path& folder, const std::string& stem,
                         const std::string& text) {
  std::string pattern = ((folder.empty() ? fs::path(".") : folder) / ("." + stem + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) fail_input(shown.string(), "cannot write: " + errno_text(errno));
  const fs::path temporary = pattern;
  std::size_t done = 0;
  int error = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = errno;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && ::fchmodat(AT_FDCWD, temporary.c_str(), 0666 & ~current_umask(), 0) != 0) error = errno;
  if (error != 0) {
    ::unlink(temporary.c_str());
    fail_input(shown.string(), "cannot write: " + errno_text(error));
  }
  return temporary;
}

}  // namespace

std::string read_text_file(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) fail_input(path.string(), "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_input(path.string(), "cannot open file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) fail_input(path.string(), "cannot read");
  return buffer.str();
}

nlohmann::json read_json_file(const fs::path& path) {
  const std::string text = read_text_file(path);
  last_json_file() = path.string();
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // Turn the byte offset into a line and column a person can jump to.
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    fail_input(path.string(), "malformed JSON at line " + std::to_string(line) + ", column " +
                                  std::to_string(column));
  } catch (const nlohmann::json::exception& e) {
    // A number beyond the range of a double, e.g. 1e400 ("number overflow parsing '1e400'").
    const std::string what = e.what();
    const std::size_t cut = what.find("] ");
    fail_input(path.string(), "malformed JSON: " + (cut == std::string::npos ? what : what.substr(cut + 2)));
  }
}

std::string last_json_file_read() { return last_json_file(); }

void check_output_file(const fs::path& path) {
  if (path.empty()) fail_input("--out", "an empty path");
  struct stat st {};
  const std::string kind = kind_at(path, st);
  if (!kind.empty() && kind != "file")
    fail_input(path.string(), "is " + kind + "; refusing to replace it with an output file");
  if (kind == "file" && ::access(path.c_str(), W_OK) != 0)
    fail_input(path.string(), "cannot write: " + errno_text(errno));
  check_writable_ancestor(path, path.parent_path());
}

void check_output_dir(const fs::path& dir, const std::vector<std::string>& names) {
  if (dir.empty()) fail_input("--out", "an empty path");
  struct stat st {};
  if (::stat(dir.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) fail_input(dir.string(), "exists and is not a directory");
    for (const auto& name : names) {
      struct stat inner {};
      const std::string kind = kind_at(dir / name, inner);
      if (!kind.empty() && kind != "file")
        fail_input((dir / name).string(), "is " + kind + "; refusing to replace it with an output file");
    }
  } else if (::lstat(dir.c_str(), &st) == 0) {
    fail_input(dir.string(), "is a symbolic link to nothing");
  }
  check_writable_ancestor(dir, dir);
}

void write_text_file_atomically(const fs::path& path, const std::string& text) {
  check_output_file(path);
  MadeFolders folders;
  folders.make(path, path.parent_path());
  const fs::path temporary = write_temporary(path, path.parent_path(), path.filename().string(), text);
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    fail_input(path.string(), "cannot write: " + errno_text(error));
  }
  folders.keep();
}

void write_folder_atomically(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> names;
  for (const auto& [name, text] : files) names.push_back(name);
  check_output_dir(dir, names);
  const fs::path target = fs::exists(dir) ? fs::canonical(dir) : fs::absolute(dir).lexically_normal();
  fs::path parent = target.parent_path();
  MadeFolders folders;
  folders.make(dir, parent);
  std::string pattern = (parent / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  if (!::mkdtemp(pattern.data())) fail_input(dir.string(), "cannot write: " + errno_text(errno));
  const fs::path staging = pattern;
  struct Cleanup {
    fs::path path;
    ~Cleanup() {
      if (!path.empty()) {
        std::error_code ignored;
        fs::remove_all(path, ignored);
      }
    }
  } cleanup{staging};
  for (const auto& [name, text] : files) {
    const fs::path temporary = write_temporary(dir / name, staging, name, text);
    if (::rename(temporary.c_str(), (staging / name).c_str()) != 0)
      fail_input((dir / name).string(), "cannot write: " + errno_text(errno));
  }
  ::chmod(staging.c_str(), 0777 & ~current_umask());
  struct stat st {};
  if (::stat(target.c_str(), &st) != 0) {
    if (::rename(staging.c_str(), target.c_str()) != 0) fail_input(dir.string(), "cannot write: " + errno_text(errno));
  } else {
    // The folder is there (maybe with other files of the user's): every file is complete
    // before the first is moved in, and a rename within one file system does not fail halfway.
    for (const auto& name : names)
      if (::rename((staging / name).c_str(), (target / name).c_str()) != 0)
        fail_input((dir / name).string(), "cannot write: " + errno_text(errno));
  }
  folders.keep();
}

void finish_standard_output() {
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    const int error = errno;
    std::clearerr(stdout);
    fail_input("standard output", "cannot write: " + errno_text(error ? error : EIO));
  }
}

}  // namespace agvroute
