#include "seaforce/core/build_info.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <string>

namespace seaforce {
namespace {

TEST(BuildInfo, VersionIsTheProjectVersion) {
  EXPECT_EQ(build_info().version, SEAFORCE_PROJECT_VERSION);
}

TEST(BuildInfo, RevisionIsAGitDescriptionOrUnknown) {
  const std::string revision(build_info().revision);
  // `git describe --always --dirty`: an abbreviated hash, or tag-N-gHASH, maybe "-dirty".
  EXPECT_TRUE(
      revision == "unknown" ||
      std::regex_match(revision, std::regex("([A-Za-z0-9._/-]+-g)?[0-9a-f]{4,40}(-dirty)?")))
      << revision;
}

TEST(BuildInfo, LineNamesVersionRevisionCompilerAndLibrary) {
  const BuildInfo b = build_info();
  EXPECT_EQ(build_info_line(), "seaforce " + std::string(b.version) + " (" +
                                   std::string(b.revision) + ", " + std::string(b.compiler) + ", " +
                                   std::string(b.standard_library) + ")");
#if defined(__GLIBCXX__)
  EXPECT_EQ(b.standard_library, "libstdc++");
#endif
  EXPECT_FALSE(b.compiler.empty());
}

}  // namespace
}  // namespace seaforce
