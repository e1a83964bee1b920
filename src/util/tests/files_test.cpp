// Outputs: written whole or not at all, never onto something that is not a regular file.
#include <gtest/gtest.h>

#include "testing/scratch_dir.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "util/errors.hpp"
#include "util/files.hpp"

using namespace agvroute;
namespace fs = std::filesystem;

namespace {

using testkit::slurp;

class Files : public testkit::ScratchDirTest {
 protected:
  std::set<std::string> names(const fs::path& folder) const {
    std::set<std::string> out;
    for (const auto& entry : fs::directory_iterator(folder)) out.insert(entry.path().filename().string());
    return out;
  }
  static std::string error_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

}  // namespace

TEST_F(Files, NonRegularTargetsAreRefusedAndLeftAlone) {
  const fs::path fifo = dir_ / "fifo", folder = dir_ / "folder", link = dir_ / "link";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  fs::create_directory(folder);
  fs::create_symlink("elsewhere", link);
  EXPECT_NE(error_of([&] { write_text_file_atomically(fifo, "x"); }).find("is a FIFO"), std::string::npos);
  EXPECT_NE(error_of([&] { write_text_file_atomically(folder, "x"); }).find("is a directory"), std::string::npos);
  EXPECT_NE(error_of([&] { write_text_file_atomically(link, "x"); }).find("is a symbolic link"), std::string::npos);
  EXPECT_NE(error_of([] { check_output_file("/dev/null"); }).find("/dev/null: is a device"), std::string::npos);
  EXPECT_NE(error_of([&] { check_output_file(fifo / "below"); }).find("is not a directory"), std::string::npos);
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(names(dir_), (std::set<std::string>{"fifo", "folder", "link"}));  // no temporary left
}

TEST_F(Files, AFileIsReplacedWholeAndFoldersAreMadeForIt) {
  const fs::path path = dir_ / "a" / "b" / "out.txt";
  write_text_file_atomically(path, "one\n");
  write_text_file_atomically(path, "two\n");
  EXPECT_EQ(slurp(path), "two\n");
  EXPECT_EQ(names(path.parent_path()), std::set<std::string>{"out.txt"});
}

TEST_F(Files, AFolderAppearsCompleteOrNotAtAll) {
  const fs::path out = dir_ / "sim";
  write_folder_atomically(out, {{"a.json", "1"}, {"b.json", "2"}});
  EXPECT_EQ(names(out), (std::set<std::string>{"a.json", "b.json"}));
  EXPECT_EQ(names(dir_), std::set<std::string>{"sim"});  // no staging folder left

  // An existing folder keeps the user's other files; ours are replaced.
  std::ofstream(out / "notes.txt") << "mine";
  write_folder_atomically(out, {{"a.json", "3"}, {"b.json", "4"}});
  EXPECT_EQ(slurp(out / "a.json"), "3");
  EXPECT_EQ(slurp(out / "notes.txt"), "mine");

  // One of the names is a directory: refused before anything is written.
  fs::remove(out / "b.json");
  fs::create_directory(out / "b.json");
  EXPECT_NE(error_of([&] { write_folder_atomically(out, {{"a.json", "5"}, {"b.json", "6"}}); }).find("b.json: is a directory"),
            std::string::npos);
  EXPECT_EQ(slurp(out / "a.json"), "3");
  EXPECT_EQ(names(dir_), std::set<std::string>{"sim"});
}

TEST_F(Files, AFolderUnderAFileIsRefusedAndNothingIsLeft) {
  std::ofstream(dir_ / "plain") << "x";
  EXPECT_NE(error_of([&] { write_folder_atomically(dir_ / "plain" / "sim", {{"a", "1"}}); }).find("is not a directory"),
            std::string::npos);
  EXPECT_NE(error_of([&] { write_folder_atomically(dir_ / "plain", {{"a", "1"}}); }).find("not a directory"),
            std::string::npos);
  EXPECT_EQ(names(dir_), std::set<std::string>{"plain"});
}

TEST_F(Files, JsonTypeErrorsCanNameTheLastFileRead) {
  std::ofstream(dir_ / "in.json") << R"({"id": "seven"})";
  read_json_file(dir_ / "in.json");
  EXPECT_EQ(last_json_file_read(), (dir_ / "in.json").string());
}
