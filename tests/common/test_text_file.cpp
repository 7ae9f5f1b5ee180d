// readTextFile: only regular files, a size cap, a BOM skipped, line ends normalised.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "tamp/common/text_file.h"

namespace tamp::common {
namespace {

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "/text_file_" + name;
}

std::string problemOf(const std::string& path, std::uintmax_t cap = kMaxInputFileBytes) {
  try {
    readTextFile(path, cap);
  } catch (const FileReadError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": " + e.problem());
    return e.problem();
  }
  ADD_FAILURE() << "no error for " << path;
  return "";
}

TEST(TextFile, ReadsARegularFile) {
  const std::string path = temp("plain.txt");
  std::ofstream(path) << "a b\nc\n";
  EXPECT_EQ(readTextFile(path), "a b\nc\n");
}

TEST(TextFile, RefusesWhatIsNotARegularFile) {
  EXPECT_EQ(problemOf("/nonexistent/x.txt"), "cannot open the file for reading: no such file");
  EXPECT_EQ(problemOf(::testing::TempDir()), "is a directory, expected a regular file");
  // Would read forever: refused before the first byte.
  EXPECT_NE(problemOf("/dev/zero").find("is not a regular file"), std::string::npos);
  const std::string fifo = temp("fifo");
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A FIFO without a writer must neither block nor be read.
  EXPECT_NE(problemOf(fifo).find("is not a regular file"), std::string::npos);
  std::filesystem::remove(fifo);
}

TEST(TextFile, CapsTheSize) {
  const std::string path = temp("big.txt");
  std::ofstream(path) << std::string(2000, 'x');
  EXPECT_EQ(readTextFile(path, 2000).size(), 2000u);
  EXPECT_EQ(problemOf(path, 1999),
            "is 2000 bytes, more than the 1999 bytes an input file may have");
  EXPECT_EQ(kMaxInputFileBytes, 64u << 20);
}

TEST(TextFile, SkipsAByteOrderMarkAndNormalisesLineEnds) {
  const std::string path = temp("bom.txt");
  std::ofstream(path, std::ios::binary) << "\xEF\xBB\xBF"
                                        << "a\r\nb\rc\n\r";
  EXPECT_EQ(readTextFile(path), "a\nb\nc\n\n");
  EXPECT_EQ(normaliseText("x\xEF\xBB\xBF"), "x\xEF\xBB\xBF") << "only a leading BOM is dropped";
  EXPECT_EQ(normaliseText(""), "");
}

}  // namespace
}  // namespace tamp::common
