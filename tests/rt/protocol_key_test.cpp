#include "seaforce/rt/protocol_key.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "seaforce/core/config_error.hpp"

namespace seaforce::rt {
namespace {

namespace fs = std::filesystem;

class KeyFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("seaforce_key_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text, mode_t mode = 0600) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    ::chmod(path.c_str(), mode);
    return path;
  }
  static std::string message_of(const std::string& path) {
    try {
      (void)read_key_file(path);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

const std::string kHex = "000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f";

TEST_F(KeyFile, ReadsSixtyFourHexDigitsWithOrWithoutNewline) {
  const ProtocolKey a = read_key_file(write("a", kHex + "\n"));
  const ProtocolKey b = read_key_file(write("b", kHex, 0400));
  for (std::size_t i = 0; i < kProtocolKeySize; ++i) {
    EXPECT_EQ(a.bytes()[i], i);
    EXPECT_EQ(b.bytes()[i], i);
  }
}

TEST_F(KeyFile, RefusesMissingShortLongMalformedAndExposedFilesWithTheReason) {
  EXPECT_NE(message_of((dir_ / "none").string()).find("cannot open"), std::string::npos);
  EXPECT_NE(message_of((dir_ / "none").string()).find("seaforce keygen"), std::string::npos);
  EXPECT_NE(message_of(write("short", kHex.substr(0, 40))).find("found 40 bytes"),
            std::string::npos);
  EXPECT_NE(message_of(write("long", kHex + "00\n")).find("more than 65"), std::string::npos);
  EXPECT_NE(message_of(write("bad", "zz" + kHex.substr(2))).find("non-hexadecimal"),
            std::string::npos);
  EXPECT_NE(message_of(write("world", kHex, 0644)).find("mode 0644"), std::string::npos);
  EXPECT_NE(message_of(write("group", kHex, 0640)).find("group or others"), std::string::npos);
  EXPECT_NE(message_of(dir_.string()).find("not a regular file"), std::string::npos);
  EXPECT_NE(message_of(write("named", kHex, 0604)).find("--key-file = '"), std::string::npos)
      << "names the option and the path";
}

TEST_F(KeyFile, GeneratedKeysAreReadableFreshAndNeverOverwritten) {
  const std::string a = (dir_ / "a.key").string();
  const std::string b = (dir_ / "b.key").string();
  write_new_key_file(a);
  write_new_key_file(b);
  struct stat info {};
  ASSERT_EQ(::stat(a.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0600u);
  const ProtocolKey ka = read_key_file(a);
  const ProtocolKey kb = read_key_file(b);
  EXPECT_FALSE(std::equal(ka.bytes().begin(), ka.bytes().end(), kb.bytes().begin()));
  EXPECT_THROW(write_new_key_file(a), ConfigError);
  const ProtocolKey again = read_key_file(a);
  EXPECT_TRUE(std::equal(ka.bytes().begin(), ka.bytes().end(), again.bytes().begin()));
}

}  // namespace
}  // namespace seaforce::rt
