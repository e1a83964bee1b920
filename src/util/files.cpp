#include "util/files.hpp"

#include <fstream>
#include <sstream>

#include "util/errors.hpp"

namespace agvroute {

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_input(path.string(), "cannot open file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

nlohmann::json read_json_file(const std::filesystem::path& path) {
  const std::string text = read_text_file(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // Turn the byte offset into a line and column a person can jump to.
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    fail_input(path.string(), "malformed JSON at line " + std::to_string(line) + ", column " +
                                  std::to_string(column));
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond the range of a double, e.g. 1e400 ("number overflow parsing '1e400'").
    const std::string what = e.what();
    const std::size_t cut = what.find("] ");
    fail_input(path.string(), "malformed JSON: " + (cut == std::string::npos ? what : what.substr(cut + 2)));
  }
}

void write_text_file_atomically(const std::filesystem::path& path, const std::string& text) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::filesystem::path temporary = path;
  temporary += ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) fail_input(path.string(), "cannot open file for writing");
    out << text;
    out.flush();
    if (!out) fail_input(path.string(), "write failed");
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace agvroute
