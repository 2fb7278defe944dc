#include "core/io.h"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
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

TEST_F(IoTest, ReadUserFileReadsARegularFileAndALinkToOne) {
  const std::string path = write("a.yaml", std::string("a: 1\n\0b", 7));
  EXPECT_EQ(read_user_file(path, kYamlFile), std::string("a: 1\n\0b", 7));
  fs::create_symlink(path, file("link.yaml"));
  EXPECT_EQ(read_user_file(file("link.yaml"), kYamlFile), std::string("a: 1\n\0b", 7));
  EXPECT_EQ(user_file_problem(file("link.yaml"), kYamlFile), "");
  EXPECT_EQ(read_user_file(write("empty.yaml", ""), kYamlFile), "");
}

TEST_F(IoTest, AFifoIsRefusedAtOnceAndNeverOpened) {
  const std::string fifo = file("pipe.yaml");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string msg = user_error([&] { read_user_file(fifo, kYamlFile); });
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
  EXPECT_EQ(msg, "cannot read '" + fifo + "': is a FIFO (named pipe), not a regular file");
  fs::create_symlink(fifo, file("to_pipe.yaml"));
  EXPECT_NE(user_error([&] { read_user_file(file("to_pipe.yaml"), kMlpFile); }).find("is a FIFO"), std::string::npos);
}

TEST_F(IoTest, DevicesDirectoriesAndSocketsAreNotFiles) {
  EXPECT_EQ(user_file_problem("/dev/zero", kYamlFile), "is a character device, not a regular file");
  EXPECT_EQ(user_file_problem("/dev/null", kYamlFile), "is a character device, not a regular file");
  EXPECT_EQ(user_file_problem(dir_.string(), kYamlFile), "is a directory, not a regular file");
  fs::create_symlink("/dev/zero", file("zero.mlp"));
  const std::string msg = user_error([&] { read_user_file(file("zero.mlp"), kMlpFile); });
  EXPECT_NE(msg.find("zero.mlp': is a character device"), std::string::npos) << msg;
  const std::string sock = file("s.sock");
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  ASSERT_LT(sock.size(), sizeof addr.sun_path);
  std::copy(sock.begin(), sock.end(), addr.sun_path);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  EXPECT_EQ(user_file_problem(sock, kYamlFile), "is a socket, not a regular file");
  ::close(fd);
}

TEST_F(IoTest, LinkLoopsDanglingLinksAndLongNamesAreNamed) {
  fs::create_symlink("loop.yaml", file("loop.yaml"));
  EXPECT_EQ(user_file_problem(file("loop.yaml"), kYamlFile),
            "is a symbolic link loop (too many levels of symbolic links)");
  fs::create_symlink("gone.yaml", file("dangling.yaml"));
  EXPECT_EQ(user_file_problem(file("dangling.yaml"), kYamlFile),
            "is a dangling symbolic link (to 'gone.yaml', which does not exist)");
  const std::string long_name = file(std::string(300, 'a') + ".yaml");
  EXPECT_NE(user_file_problem(long_name, kYamlFile).find("too long"), std::string::npos);
  EXPECT_EQ(user_file_problem(file("absent.yaml"), kYamlFile), "No such file or directory");
  EXPECT_EQ(user_file_problem(write("f", "x") + "/below.yaml", kYamlFile), "Not a directory");
  EXPECT_EQ(user_file_problem("", kYamlFile), "no file named (an empty path)");
}

TEST_F(IoTest, AFileOverItsLimitIsRefusedBeforeItIsRead) {
  const std::string path = write("big.yaml", std::string(100, 'x'));
  EXPECT_EQ(read_user_file(path, FileLimit{100, "a test file"}).size(), 100u);
  EXPECT_EQ(user_error([&] {
              read_user_file(path, FileLimit{99, "a test file"});
            }),
            "cannot read '" + path + "': is 100 bytes, more than the 99 bytes allowed for a test file");
  // A sparse 50 MB file: refused from its size alone, nothing is allocated.
  const std::string sparse = file("sparse.yaml");
  { std::ofstream(sparse, std::ios::binary) << "a: 1\n"; }
  fs::resize_file(sparse, 50'000'000);
  EXPECT_NE(user_error([&] {
              read_user_file(sparse, kYamlFile);
            }).find("is 50000000 bytes, more than the 4 MiB allowed for a YAML config or scenario"),
            std::string::npos);
}

TEST_F(IoTest, ProcFilesReadWithinTheLimit) {
  // /proc files report size 0 and are read to their end, still bounded.
  EXPECT_NE(read_user_file("/proc/self/status", kYamlFile).find("Name:"), std::string::npos);
  EXPECT_NE(user_error([] {
              read_user_file("/proc/self/maps", FileLimit{16, "a test file"});
            }).find("holds more than the 16 bytes allowed for a test file"),
            std::string::npos);
}

TEST_F(IoTest, PathKindTellsDirectoriesFromTheRestAndNamesUnresolvablePaths) {
  EXPECT_EQ(path_kind(dir_.string(), "--out"), PathKind::kDirectory);
  EXPECT_EQ(path_kind(write("f.txt", "x"), "--out"), PathKind::kOther);
  EXPECT_EQ(path_kind(file("absent"), "--out"), PathKind::kMissing);
  EXPECT_EQ(path_kind(file("absent/below"), "--out"), PathKind::kMissing);
  fs::create_directory_symlink(dir_, file("to_dir"));
  EXPECT_EQ(path_kind(file("to_dir"), "--out"), PathKind::kDirectory);
  fs::create_symlink("loop", file("loop"));
  EXPECT_EQ(user_error([&] { path_kind(file("loop"), "--runs"); }),
            "--runs '" + file("loop") + "': is a symbolic link loop (too many levels of symbolic links)");
  fs::create_symlink("gone", file("dangling"));
  EXPECT_NE(user_error([&] { path_kind(file("dangling"), "--out"); }).find("is a dangling symbolic link"),
            std::string::npos);
  EXPECT_NE(user_error([&] { path_kind(std::string(300, 'd'), "--out"); }).find("too long"), std::string::npos);
  EXPECT_NE(user_error([] { path_kind("", "--out"); }).find("an empty path"), std::string::npos);
}

TEST_F(IoTest, ResolveInputPathPrefersWhatIsThereEvenWhenItCannotBeRead) {
  const std::string tree = file("tree");
  fs::create_directories(fs::path(tree) / "configs");
  { std::ofstream(fs::path(tree) / "configs" / "a.yaml") << "a: 1\n"; }
  EXPECT_EQ(resolve_input_path("configs/a.yaml", tree), tree + "/configs/a.yaml");  // not here: the tree's
  EXPECT_EQ(resolve_input_path("configs/b.yaml", tree), "configs/b.yaml");          // nowhere: as given
  EXPECT_EQ(resolve_input_path("/abs/a.yaml", tree), "/abs/a.yaml");
  EXPECT_EQ(resolve_input_path("", tree), "");
  fs::create_symlink("loop", file("loop"));
  EXPECT_EQ(resolve_input_path(file("loop"), tree), file("loop"));
  const std::string long_name(300, 'n');
  EXPECT_EQ(resolve_input_path(long_name, tree), long_name);  // a name too long is the user's, not the tree's
}

}  // namespace
}  // namespace tandem
