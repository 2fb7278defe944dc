#include "core/io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/files.h"

namespace tandem {
namespace {

namespace fs = std::filesystem;
using testing::read_all;
using testing::user_error;

class IoTest : public testing::TempDirTest {
 protected:
  IoTest() : TempDirTest("tandem_io") {}
};

TEST_F(IoTest, ACompleteFileLandsAndReplacesTheOldOne) {
  const std::string path = file("x.json");
  write_file_atomic(path, std::string("old"));
  write_file_atomic(path, std::string("{\"a\": 1}\n\0binary", 16));
  EXPECT_EQ(read_all(path), std::string("{\"a\": 1}\n\0binary", 16));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  write_file_atomic(path, [](std::ostream& out) { out << "streamed " << 42; });
  EXPECT_EQ(read_file(path), "streamed 42");
  EXPECT_EQ(std::vector<fs::path>(fs::directory_iterator(dir_), {}), std::vector<fs::path>{path});
}

TEST_F(IoTest, AFullDeviceIsAUserErrorNamingThePath) {
  ASSERT_TRUE(fs::exists("/dev/full"));
  const std::string msg = user_error([] { write_file_atomic("/dev/full", std::string(100000, 'x')); });
  EXPECT_NE(msg.find("cannot write '/dev/full': No space left on device"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists("/dev/full.tmp"));
  EXPECT_NE(user_error([] { write_file_atomic("/dev/full", [](std::ostream& out) { out << "x"; }); }).find("/dev/full"),
            std::string::npos);
  write_file_atomic("/dev/null", std::string("a device that takes everything"));
}

TEST_F(IoTest, APathInAMissingDirectoryThrowsAndLeavesNothing) {
  const std::string path = file("no_such_dir/x.json");
  const std::string msg = user_error([&] { write_file_atomic(path, std::string("x")); });
  EXPECT_NE(msg.find("cannot write '" + path + "': No such file or directory"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_FALSE(fs::exists(file("no_such_dir")));
  const std::string dir_msg = user_error([&] { write_file_atomic(dir_.string(), std::string("x")); });
  EXPECT_NE(dir_msg.find("Is a directory"), std::string::npos) << dir_msg;
}

TEST_F(IoTest, AFailedFillLeavesTheOldFileAndNoTemporary) {
  const std::string path = file("keep.txt");
  write_file_atomic(path, std::string("kept"));
  const std::string msg = user_error([&] {
    write_file_atomic(path, [](std::ostream& out) {
      out << "partial";
      out.setstate(std::ios::badbit);
    });
  });
  EXPECT_NE(msg.find("cannot write '" + path + "'"), std::string::npos) << msg;
  EXPECT_EQ(read_all(path), "kept");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST_F(IoTest, AppendsGrowAFileAndFailuresNameIt) {
  const std::string path = file("log.csv");
  append_to_file(path, "a,b\n");
  append_to_file(path, "1,2\n");
  EXPECT_EQ(read_file(path), "a,b\n1,2\n");
  EXPECT_NE(user_error([] { append_to_file("/dev/full", "x"); }).find("cannot write '/dev/full': No space left"),
            std::string::npos);
  EXPECT_NE(user_error([&] { append_to_file(file("no_such_dir/log.csv"), "x"); }).find("No such file or directory"),
            std::string::npos);
}

TEST_F(IoTest, ReadFileNamesAMissingFile) {
  const std::string msg = user_error([&] { read_file(file("absent.bin")); });
  EXPECT_NE(msg.find("cannot read '" + file("absent.bin") + "': No such file or directory"), std::string::npos) << msg;
}

}  // namespace
}  // namespace tandem
