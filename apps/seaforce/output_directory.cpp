#include "output_directory.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "command_registry.hpp"

namespace seaforce::cli {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void cannot_write(const fs::path& file, int error) {
  throw std::runtime_error(file.string() + ": cannot write: " + std::strerror(error));
}

// mkdtemp()/mkstemp() want a writable template ending in XXXXXX.
std::vector<char> temporary_template(const fs::path& beside) {
  const std::string text =
      (beside.parent_path() / ("." + beside.filename().string() + ".seaforce-XXXXXX")).string();
  return {text.begin(), text.end() + 1};
}

// True when replacing the directory loses nothing seaforce did not write: it is empty, or it is
// an earlier output (it holds the marker).
bool is_replaceable(const fs::path& directory) {
  std::error_code error;
  if (fs::exists(directory / kOutputMarker, error)) return true;
  return fs::is_empty(directory, error) && !error;
}

void write_all(int fd, const fs::path& file, std::string_view text) {
  while (!text.empty()) {
    const ssize_t written = ::write(fd, text.data(), text.size());
    if (written < 0 && errno == EINTR) continue;
    if (written < 0) cannot_write(file, errno);
    text.remove_prefix(static_cast<std::size_t>(written));
  }
}

}  // namespace

OutputDirectory::OutputDirectory(fs::path target, std::string_view verb) {
  std::error_code error;
  // Symbolic links in the path are resolved, so that the rename replaces the directory they
  // lead to, not the link.
  target_ = fs::weakly_canonical(fs::absolute(target), error);
  if (error) target_ = fs::absolute(target).lexically_normal();
  if (target_.filename().empty()) target_ = target_.parent_path();
  if (target_ == target_.root_path()) {
    throw UsageError("--out " + target.string() + ": cannot write into the root directory");
  }
  const fs::file_status status = fs::status(target_, error);
  if (fs::exists(status) && !fs::is_directory(status)) {
    throw UsageError("--out " + target.string() + ": exists and is not a directory");
  }
  if (fs::exists(status) && !is_replaceable(target_)) {
    throw UsageError("--out " + target.string() +
                     ": the directory exists and holds files seaforce did not write (no " +
                     std::string(kOutputMarker) +
                     " in it), which replacing it would delete: give a new or empty directory");
  }
  fs::create_directories(target_.parent_path(), error);
  if (error) {
    throw std::runtime_error(target_.parent_path().string() +
                             ": cannot create the output directory: " + error.message());
  }
  std::vector<char> name = temporary_template(target_);
  if (::mkdtemp(name.data()) == nullptr) {
    throw std::runtime_error(target_.string() + ": cannot create the output directory beside it: " +
                             std::strerror(errno));
  }
  staging_ = name.data();
  on_interrupt_.arm(staging_);
  // mkdtemp() makes the directory private (0700); outputs are as readable as any other file.
  ::chmod(staging_.c_str(), 0755);
  write_text_file(staging_ / kOutputMarker, "written by seaforce " + std::string(verb) + "\n");
}

OutputDirectory::~OutputDirectory() {
  if (committed_ || staging_.empty()) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void OutputDirectory::commit() {
  std::error_code error;
  if (!fs::exists(target_, error)) {
    if (::rename(staging_.c_str(), target_.c_str()) != 0) cannot_write(target_, errno);
    committed_ = true;
    on_interrupt_.release();
    return;
  }
  // Checked again: something may have been put there while the verb ran.
  if (!fs::is_directory(target_, error) || !is_replaceable(target_)) {
    throw std::runtime_error(target_.string() +
                             ": cannot replace it: it no longer holds only a seaforce output; "
                             "this run's files are left in " +
                             staging_.string());
  }
  // Swap the two directories in one step; the staging path then holds the previous output.
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    committed_ = true;
    // The staging path now holds the previous output: a signal still removes it.
    fs::remove_all(staging_, error);
    on_interrupt_.release();
    return;
  }
  if (errno != EINVAL && errno != ENOSYS) cannot_write(target_, errno);
  // A file system without the exchange: move the old output aside, then the new one in.
  const fs::path previous = staging_.string() + ".previous";
  if (::rename(target_.c_str(), previous.c_str()) != 0) cannot_write(target_, errno);
  if (::rename(staging_.c_str(), target_.c_str()) != 0) {
    const int failure = errno;
    ::rename(previous.c_str(), target_.c_str());
    cannot_write(target_, failure);
  }
  committed_ = true;
  on_interrupt_.release();
  fs::remove_all(previous, error);
}

OutputFile::OutputFile(const fs::path& file, fs::path shown)
    : file_(shown.empty() ? file : std::move(shown)) {
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) cannot_write(file_, errno);
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
}

void OutputFile::write(std::string_view text) {
  constexpr std::size_t kBufferBytes = 1 << 16;
  buffer_.append(text);
  if (buffer_.size() >= kBufferBytes) flush();
}

void OutputFile::flush() {
  write_all(fd_, file_, buffer_);
  buffer_.clear();
}

void OutputFile::close() {
  flush();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) cannot_write(file_, errno);
}

void write_text_file(const fs::path& file, std::string_view text) {
  OutputFile out(file);
  out.write(text);
  out.close();
}

StagedFile::StagedFile(const fs::path& target) : target_(fs::absolute(target)) {
  std::error_code error;
  const fs::file_status status = fs::status(target, error);
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    // A device or a pipe (/dev/null, /dev/stdout): there is nothing to replace, write to it.
    staging_ = target;
    return;
  }
  std::vector<char> name = temporary_template(target_);
  const int fd = ::mkstemp(name.data());
  if (fd < 0) cannot_write(target, errno);
  staging_ = name.data();
  staged_ = true;
  on_interrupt_.arm(staging_);
  ::fchmod(fd, 0644);  // mkstemp() makes it private; outputs are as readable as any other file
  ::close(fd);
}

StagedFile::~StagedFile() {
  if (staged_ && !committed_) ::unlink(staging_.c_str());
}

void StagedFile::commit() {
  if (staged_ && ::rename(staging_.c_str(), target_.c_str()) != 0) cannot_write(target_, errno);
  committed_ = true;
  on_interrupt_.release();
}

void replace_file(const fs::path& file, std::string_view text) {
  StagedFile staged(file);
  OutputFile out(staged.path(), file);
  out.write(text);
  out.close();
  staged.commit();
}

void write_standard_output(std::string_view text) {
  std::cout.flush();
  const std::size_t written = std::fwrite(text.data(), 1, text.size(), stdout);
  if (written != text.size() || std::fflush(stdout) != 0) {
    throw std::runtime_error(std::string("standard output: cannot write: ") + std::strerror(errno));
  }
}

}  // namespace seaforce::cli
