// A configuration path that is not a small UTF-8 text file is refused with a message that says
// what it is, before anything is read that could block or exhaust memory.

#include "seaforce/config/config_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

namespace fs = std::filesystem;

class ScratchFile {
 public:
  explicit ScratchFile(const std::string& name)
      : path_(fs::temp_directory_path() /
              ("seaforce_config_file_" + std::to_string(::getpid()) + "_" + name)) {
    fs::remove(path_);
  }
  ~ScratchFile() {
    std::error_code ignored;
    fs::remove(path_, ignored);
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }
  void write(const std::string& bytes) const { std::ofstream(path_, std::ios::binary) << bytes; }

 private:
  fs::path path_;
};

std::string rejection(const fs::path& file) {
  try {
    (void)load_scenario(file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ConfigFile, ADeviceIsRefusedByItsKindWithoutReadingIt) {
  // /dev/zero never ends: reading it whole would run until std::bad_alloc.
  EXPECT_EQ(rejection("/dev/zero"),
            "/dev/zero: cannot read the configuration: it is a character device, not a regular "
            "file");
}

TEST(ConfigFile, AFifoIsRefusedWithoutBlocking) {
  // Opening a FIFO for reading blocks until a writer comes; none will.
  const ScratchFile fifo("fifo");
  ASSERT_EQ(::mkfifo(fifo.path().c_str(), 0600), 0);
  EXPECT_EQ(rejection(fifo.path()), fifo.path().string() +
                                        ": cannot read the configuration: it is a FIFO (named "
                                        "pipe), not a regular file");
}

TEST(ConfigFile, AFileOverTheLimitIsRefusedWithItsSize) {
  const ScratchFile big("big.yaml");
  // Valid YAML (a comment and an empty map), one byte over the limit.
  big.write("#" + std::string(kMaxConfigFileBytes - 4, ' ') + "\n{}");
  ASSERT_EQ(fs::file_size(big.path()), kMaxConfigFileBytes + 0);
  EXPECT_EQ(rejection(big.path()), "accepted");
  big.write("#" + std::string(kMaxConfigFileBytes - 3, ' ') + "\n{}");
  EXPECT_EQ(rejection(big.path()), big.path().string() +
                                       ": cannot read the configuration: it is 1048577 bytes, "
                                       "more than the 1 MiB (1048576 bytes) a configuration file "
                                       "may have");
}

TEST(ConfigFile, TextInAnotherEncodingIsRefusedAtTheByte) {
  const ScratchFile latin1("latin1.yaml");
  latin1.write("sim:\n  duration: 1\nname: \"caf\xe9\"\n");  // Latin-1 e-acute
  EXPECT_EQ(rejection(latin1.path()),
            latin1.path().string() +
                ":3: the byte 0xe9 at column 11 is not UTF-8: a binary file, or text in another "
                "encoding (save it as UTF-8)");
  // The same text in UTF-8, with characters of two, three and four bytes: cafe-acute, an arrow,
  // a mechanical arm.
  latin1.write("name: \"caf\xc3\xa9 \xe2\x86\x92 \xf0\x9f\xa6\xbe\"\n");
  EXPECT_EQ(load_scenario(latin1.path()).name, "caf\xc3\xa9 \xe2\x86\x92 \xf0\x9f\xa6\xbe");
}

TEST(ConfigFile, ABinaryFileIsRefusedAtTheFirstNulByte) {
  const ScratchFile binary("binary.yaml");
  binary.write(
      std::string("name: x\n\x7f"
                  "ELF\x02\x01\x01\x00\x00",
                  17));
  EXPECT_EQ(
      rejection(binary.path()),
      binary.path().string() + ":2: a NUL byte at column 8: this is a binary file, not YAML text");
}

TEST(ConfigFile, OverlongAndSurrogateEncodingsAreNotUtf8) {
  EXPECT_THROW(check_config_text("a: \xc0\xaf", "x"), ConfigError);          // overlong '/'
  EXPECT_THROW(check_config_text("a: \xed\xa0\x80", "x"), ConfigError);      // a surrogate
  EXPECT_THROW(check_config_text("a: \xf4\x90\x80\x80", "x"), ConfigError);  // > U+10FFFF
  EXPECT_THROW(check_config_text("a: \xe2\x86", "x"), ConfigError);          // cut short
  EXPECT_NO_THROW(check_config_text("a: \xf4\x8f\xbf\xbf", "x"));            // U+10FFFF
}

// The system's reason, for any user: root included (as CI runs), for whom no permission bits
// deny a read, the path itself can: one that goes through a regular file as if it were a
// directory cannot be opened by anybody, and a directory opens but is not a file.
TEST(ConfigFile, AnUnreadableFileSaysWhy) {
  const ScratchFile plain("plain.yaml");
  plain.write("{}");
  const fs::path through = plain.path() / "scenario.yaml";
  EXPECT_EQ(rejection(through),
            through.string() + ": cannot read the configuration: Not a directory");
  const fs::path directory = fs::temp_directory_path();
  EXPECT_EQ(rejection(directory), directory.string() +
                                      ": cannot read the configuration: it is a directory, not a "
                                      "regular file");
  if (::geteuid() == 0) return;  // root reads a file without read permission
  const ScratchFile locked("locked.yaml");
  locked.write("{}");
  fs::permissions(locked.path(), fs::perms::none);
  EXPECT_EQ(rejection(locked.path()),
            locked.path().string() + ": cannot read the configuration: Permission denied");
}

}  // namespace
}  // namespace seaforce
