// Whole-file reads and atomic writes (io/files.hpp): a path that is no readable regular file of
// the allowed size is a problem in words, never an exception from the stream library.
#include "tensegrone/io/files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tensegrone/core/error.hpp"

namespace tensegrone::io {
namespace {

namespace fs = std::filesystem;

struct Files : testing::Test {
  fs::path dir = fs::temp_directory_path() / ("tensegrone-files-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(Files, TryReadFileSaysWhatIsWrong) {
  std::string out = "kept";
  EXPECT_EQ(tryReadFile((dir / "none").string(), 100, out), "does not exist");
  EXPECT_EQ(tryReadFile(dir.string(), 100, out), "is a directory");
  EXPECT_EQ(tryReadFile("/dev/null", 100, out), "is not a regular file");
  EXPECT_EQ(out, "kept");
  std::ofstream(dir / "a.txt") << std::string(2u << 20, 'x');
  EXPECT_EQ(tryReadFile((dir / "a.txt").string(), 1u << 20, out),
            "is larger than 1 MiB (2097152 bytes)");
  EXPECT_EQ(tryReadFile((dir / "a.txt").string(), 2u << 20, out), "");
  EXPECT_EQ(out.size(), 2u << 20);
  if (::geteuid() != 0) {  // root reads anything
    fs::permissions(dir / "a.txt", fs::perms::none);
    EXPECT_EQ(tryReadFile((dir / "a.txt").string(), 2u << 20, out).rfind("cannot be read (", 0),
              0u);
  }
}

TEST_F(Files, ReadFileThrowsInputErrorNamingThePath) {
  try {
    readFile(dir.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.string() + ": is a directory");
  }
}

TEST_F(Files, WriteReplacesWholeAndLeavesNoTemporary) {
  const std::string p = (dir / "out.txt").string();
  writeFileAtomically(p, "first, longer text\n");
  writeFileAtomically(p, "second\n");
  EXPECT_EQ(readFile(p), "second\n");
  EXPECT_FALSE(fs::exists(p + ".tmp~"));
  EXPECT_THROW(writeFileAtomically((dir / "no" / "such" / "x").string(), "y"), InputError);
}

}  // namespace
}  // namespace tensegrone::io
