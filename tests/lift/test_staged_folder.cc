// StagedFolder (lift/output.h): a result folder never deletes what its program
// did not write, never touches the working directory or its parents, and
// leaves no staging folder after a failure or SIGINT / SIGTERM.
#include "lift/output.h"

#include <rbdl/rbdl_errors.h>

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

using sinew::lift::StagedFolder;
using sinew::lift::writeTextFile;
namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Each test in a fresh, empty working directory (restored afterwards).
class StagedFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    previous_ = fs::current_path();
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::path(::testing::TempDir()) / ("staged-folder-" + std::to_string(::getpid())) /
            info->name();
    fs::remove_all(root_);
    fs::create_directories(root_ / "work");
    fs::current_path(root_ / "work");
  }
  void TearDown() override {
    fs::current_path(previous_);
    fs::remove_all(root_);
  }
  /// The message of the RBDLInvalidFileError that `make` throws ("" if none).
  template <typename F>
  static std::string refusal(F make) {
    try {
      make();
    } catch (const RigidBodyDynamics::Errors::RBDLInvalidFileError& e) {
      return e.what();
    }
    return "";
  }
  /// A complete (or incomplete) result of one file `summary.json` holding `text`.
  static void writeResult(const std::string& folder, const std::string& text,
                          bool complete = true) {
    StagedFolder out(folder, "test-program");
    writeTextFile(out.file("summary.json"), text);
    out.commit(complete);
  }
  /// A run that fails after staging `text`: its StagedFolder is destroyed without commit.
  static void failedRun(const std::string& folder, const std::string& text) {
    StagedFolder failing(folder, "test-program");
    writeTextFile(failing.file("summary.json"), text);
  }
  /// Entries of the working directory whose name starts with `prefix`.
  static int countEntries(const std::string& prefix) {
    int n = 0;
    for (const fs::directory_entry& e : fs::directory_iterator("."))
      if (e.path().filename().string().rfind(prefix, 0) == 0) ++n;
    return n;
  }
  fs::path root_, previous_;
};

TEST_F(StagedFolderTest, WritesANewFolderWithItsMarker) {
  writeResult("results", "{}");
  EXPECT_EQ(readFile("results/summary.json"), "{}");
  const std::string marker = readFile(std::string("results/") + StagedFolder::kMarkerFile);
  EXPECT_NE(marker.find("status complete"), std::string::npos) << marker;
  EXPECT_NE(marker.find("entry summary.json"), std::string::npos) << marker;
  EXPECT_EQ(countEntries("results"), 1);  // no staging folder left
}

// A failed run leaves no staging folder and keeps the earlier result; a successful one
// replaces it.
TEST_F(StagedFolderTest, ReplacesItsOwnEarlierResultOnlyWhenARunSucceeds) {
  writeResult("results", "first");
  failedRun("results", "half");
  EXPECT_EQ(readFile("results/summary.json"), "first");
  EXPECT_EQ(countEntries("results"), 1);
  writeResult("results", "second");
  EXPECT_EQ(readFile("results/summary.json"), "second");
  EXPECT_EQ(countEntries("results"), 1);
}

TEST_F(StagedFolderTest, RefusesAUserFolderAndKeepsItsFiles) {
  fs::create_directory("results");
  writeTextFile("results/my_notes.txt", "notes");
  const std::string message = refusal([] { StagedFolder out("results", "test-program"); });
  EXPECT_NE(message.find("'results'"), std::string::npos) << message;
  EXPECT_NE(message.find("my_notes.txt"), std::string::npos) << message;
  EXPECT_NE(message.find("--out"), std::string::npos) << message;
  EXPECT_EQ(readFile("results/my_notes.txt"), "notes");
  EXPECT_EQ(countEntries("results"), 1);
}

TEST_F(StagedFolderTest, RefusesAResultFolderTheUserAddedFilesTo) {
  writeResult("results", "first");
  writeTextFile("results/my_notes.txt", "notes");
  EXPECT_NE(refusal([] { StagedFolder out("results", "test-program"); }).find("my_notes.txt"),
            std::string::npos);
  // The same when the note appears while the program runs.
  fs::remove("results/my_notes.txt");
  StagedFolder out("results", "test-program");
  writeTextFile(out.file("summary.json"), "second");
  writeTextFile("results/my_notes.txt", "notes");
  EXPECT_NE(refusal([&] { out.commit(); }).find("my_notes.txt"), std::string::npos);
  EXPECT_EQ(readFile("results/my_notes.txt"), "notes");
  EXPECT_EQ(readFile("results/summary.json"), "first");
}

TEST_F(StagedFolderTest, ReplacesAnEmptyFolder) {
  fs::create_directory("results");
  writeResult("results", "new");
  EXPECT_EQ(readFile("results/summary.json"), "new");
}

TEST_F(StagedFolderTest, NeverTouchesTheWorkingDirectoryOrItsParents) {
  writeTextFile("thesis.tex", "text");
  fs::create_directory("sub");
  writeTextFile("sub/figure.png", "png");
  const std::string cwd = fs::current_path().string();
  for (const std::string& folder :
       {std::string("."), std::string("./"), std::string(".."), std::string("../"),
        std::string("../.."), std::string("sub/.."), std::string("sub/../"), std::string("/"),
        std::string("//"), cwd, cwd + "/", fs::path(cwd).parent_path().string(),
        fs::path(cwd).parent_path().string() + "/", std::string("")}) {
    const std::string message = refusal([&] { StagedFolder out(folder, "test-program"); });
    EXPECT_FALSE(message.empty()) << "accepted '" << folder << "'";
  }
  EXPECT_EQ(readFile("thesis.tex"), "text");
  EXPECT_EQ(readFile("sub/figure.png"), "png");
  EXPECT_EQ(countEntries(""), 2);  // thesis.tex and sub/, nothing staged
  EXPECT_TRUE(fs::exists(root_ / "work"));
}

TEST_F(StagedFolderTest, TrailingSlashNamesTheSameFolder) {
  writeResult("res/", "first");
  EXPECT_EQ(readFile("res/summary.json"), "first");
  writeResult("res//", "second");
  EXPECT_EQ(readFile("res/summary.json"), "second");
  EXPECT_EQ(countEntries("res"), 1);
  StagedFolder out("res/", "test-program");
  EXPECT_EQ(out.folder(), "res");
}

TEST_F(StagedFolderTest, RefusesFilesAndSymbolicLinks) {
  writeTextFile("results", "a file");
  EXPECT_NE(refusal([] { StagedFolder out("results", "test-program"); }).find("not a folder"),
            std::string::npos);
  EXPECT_EQ(readFile("results"), "a file");
  fs::create_directory("elsewhere");
  writeTextFile("elsewhere/data.csv", "1,2");
  fs::create_directory_symlink("elsewhere", "link");
  EXPECT_NE(refusal([] { StagedFolder out("link", "test-program"); }).find("symbolic link"),
            std::string::npos);
  EXPECT_EQ(readFile("elsewhere/data.csv"), "1,2");
}

TEST_F(StagedFolderTest, KeepsAUserFolderNamedLikeTheStagingFolder) {
  for (const std::string& name :
       {std::string("results.partial"), "results.partial-" + std::to_string(::getpid())}) {
    fs::create_directory(name);
    writeTextFile(name + "/keep.txt", "mine");
  }
  failedRun("results", "{}");
  writeResult("results", "ok");
  EXPECT_EQ(readFile("results.partial/keep.txt"), "mine");
  EXPECT_EQ(readFile("results.partial-" + std::to_string(::getpid()) + "/keep.txt"), "mine");
  EXPECT_EQ(readFile("results/summary.json"), "ok");
  EXPECT_EQ(countEntries("results"), 3);
}

TEST_F(StagedFolderTest, AnUnfinishedRunKeepsACompleteEarlierResult) {
  writeResult("results", "converged");
  StagedFolder out("results", "test-program");
  writeTextFile(out.file("summary.json"), "interrupted");
  EXPECT_EQ(out.commit(false), "results.interrupted");
  EXPECT_EQ(readFile("results/summary.json"), "converged");
  EXPECT_EQ(readFile("results.interrupted/summary.json"), "interrupted");
  // A second interrupted run replaces the first interrupted one, still not the converged one.
  writeResult("results", "interrupted again", false);
  EXPECT_EQ(readFile("results/summary.json"), "converged");
  EXPECT_EQ(readFile("results.interrupted/summary.json"), "interrupted again");
  // A converged run replaces the converged result.
  writeResult("results", "converged again");
  EXPECT_EQ(readFile("results/summary.json"), "converged again");
}

TEST_F(StagedFolderTest, AnUnfinishedRunReplacesAnUnfinishedResult) {
  writeResult("results", "first try", false);
  StagedFolder out("results", "test-program");
  writeTextFile(out.file("summary.json"), "second try");
  EXPECT_EQ(out.commit(false), "results");
  EXPECT_EQ(readFile("results/summary.json"), "second try");
  EXPECT_FALSE(fs::exists("results.interrupted"));
}

TEST_F(StagedFolderTest, CreatesMissingParents) {
  writeResult("a/b/results", "{}");
  EXPECT_EQ(readFile("a/b/results/summary.json"), "{}");
}

using StagedFolderDeathTest = StagedFolderTest;

// SIGTERM, or SIGINT outside a solver's own handler, while a result is staged: the program
// ends by the signal and leaves no staging folder; the earlier result stays.
TEST_F(StagedFolderDeathTest, SignalsRemoveTheStagingFolder) {
  GTEST_FLAG_SET(death_test_style, "fast");  // forked: same working directory
  writeResult("results", "earlier");
  for (int signal_number : {SIGTERM, SIGINT}) {
    EXPECT_EXIT(
        {
          StagedFolder out("results", "test-program");
          writeTextFile(out.file("summary.json"), "half");
          fs::create_directory(out.file("plots"));
          ::raise(signal_number);
        },
        ::testing::KilledBySignal(signal_number), "");
    EXPECT_EQ(countEntries("results"), 1) << "signal " << signal_number;
    EXPECT_EQ(readFile("results/summary.json"), "earlier");
  }
}

}  // namespace
