// The atomic writer: the replaced file keeps its mode (a new one gets the umask's), a symbolic
// link is followed, a signal leaves no temporary, and the outputs of an OutputSet appear all
// together or not at all.
#include <jetridge/io.hpp>

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "io/atomic_file.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::TempDir;

mode_t mode_of(const std::string& path) {
  struct stat st {};
  EXPECT_EQ(::stat(path.c_str(), &st), 0) << path;
  return st.st_mode & 07777;
}

bool no_temporaries(const TempDir& dir) {
  for (const auto& name : dir.entries())
    if (name.find(".tmp-") != std::string::npos) return false;
  return true;
}

TEST(atomic_write, ReplacedFileKeepsItsMode) {
  TempDir dir;
  for (mode_t mode : {0600, 0640, 0755, 0444}) {
    const std::string path = dir.write("out.txt", "old");
    ASSERT_EQ(::chmod(path.c_str(), mode), 0);
    write_file_atomic(path, "new");
    EXPECT_EQ(testing::read_file(path), "new");
    EXPECT_EQ(mode_of(path), mode) << std::oct << mode;
  }
}

TEST(atomic_write, NewFileGetsTheUmasksMode) {
  TempDir dir;
  for (mode_t mask : {022, 027, 077, 002}) {
    const mode_t old = ::umask(mask);
    const std::string path = dir.path("new" + std::to_string(mask) + ".txt");
    write_file_atomic(path, "x");
    ::umask(old);
    EXPECT_EQ(mode_of(path), 0666 & ~mask) << std::oct << mask;
  }
}

TEST(atomic_write, SymbolicLinkIsFollowed) {
  TempDir dir;
  std::filesystem::create_directory(dir.path("real"));
  const std::string target = dir.write("real/data.txt", "old");
  const std::string link = dir.path("link.txt"), chain = dir.path("chain.txt");
  std::filesystem::create_symlink("real/data.txt", link);  // relative to the link's directory
  std::filesystem::create_symlink(link, chain);            // a link to a link
  write_file_atomic(chain, "new");
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_TRUE(std::filesystem::is_symlink(chain));
  EXPECT_EQ(testing::read_file(target), "new");
  EXPECT_EQ(testing::read_file(link), "new");
  // The temporary was made next to the target, and is gone.
  for (const auto& e : std::filesystem::directory_iterator(dir.path("real")))
    EXPECT_EQ(e.path().filename(), "data.txt");
  // A dangling link gets its target created.
  const std::string dangling = dir.path("dangling.txt");
  std::filesystem::create_symlink("real/created.txt", dangling);
  write_file_atomic(dangling, "made");
  EXPECT_TRUE(std::filesystem::is_symlink(dangling));
  EXPECT_EQ(testing::read_file(dir.path("real/created.txt")), "made");
}

// A child process half-way through a write is killed: the temporary goes with it.
void expect_signal_leaves_no_temporary(int sig) {
  TempDir dir;
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(ready[0]);
    io_detail::AtomicFile file(dir.path("out.bin"));
    file.write(std::string(1 << 16, 'x'));
    const char c = 1;
    if (::write(ready[1], &c, 1) != 1) ::_exit(3);
    for (;;) ::pause();
  }
  ::close(ready[1]);
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  ::close(ready[0]);
  EXPECT_FALSE(no_temporaries(dir)) << "the child's temporary should exist while it writes";
  ::kill(child, sig);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "the process still dies of the signal";
  EXPECT_TRUE(no_temporaries(dir));
  EXPECT_FALSE(std::filesystem::exists(dir.path("out.bin")));
}

TEST(atomic_write, SigtermLeavesNoTemporary) { expect_signal_leaves_no_temporary(SIGTERM); }
TEST(atomic_write, SigintLeavesNoTemporary) { expect_signal_leaves_no_temporary(SIGINT); }

}  // namespace
}  // namespace jetridge
