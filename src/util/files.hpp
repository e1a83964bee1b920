#pragma once
// File helpers that keep "nothing half-written, nothing replaced that is not ours" true:
//  - an output file is written to a temporary file beside it and renamed into place only once
//    complete; on any failure the temporary file (and any folder made for it) is removed;
//  - an output folder is written as a whole: its files go to a temporary sibling folder that is
//    renamed into place (or, when the folder exists, whose files are renamed into it) only once
//    every file is complete;
//  - an output path that is a directory, a FIFO, a device node or a symbolic link is refused, as
//    is one whose folder cannot be written: check_output_file/check_output_dir say so before any
//    work, and the writers check again.
// Every failure is an InputError naming the path ("out.json: cannot write: No space left on device").
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace agvroute {

std::string read_text_file(const std::filesystem::path& path);
// Parses JSON; a syntax error becomes an InputError naming the file, line and column.
nlohmann::json read_json_file(const std::filesystem::path& path);
// The last file read_json_file parsed ("" before the first): what a JSON type error met later
// most likely came from (the command line's last-resort message names it).
std::string last_json_file_read();

// InputError naming `path` unless it can be written as a regular file: it does not exist or is
// a regular file (not a directory, FIFO, device or symbolic link), and the nearest existing
// folder above it is a writable directory.
void check_output_file(const std::filesystem::path& path);
// The same for a folder of output files: `dir` does not exist or is a directory (a link to
// one is followed), each of `names` in it does not exist or is a regular file, and the nearest
// existing folder is writable.
void check_output_dir(const std::filesystem::path& dir, const std::vector<std::string>& names = {});

void write_text_file_atomically(const std::filesystem::path& path, const std::string& text);
// Writes every (name, text) into `dir`, all or nothing (see above).
void write_folder_atomically(const std::filesystem::path& dir,
                             const std::vector<std::pair<std::string, std::string>>& files);

// Flushes standard output; InputError "standard output: cannot write: ..." when that fails
// (a full disk, a closed pipe or stream).
void finish_standard_output();

}  // namespace agvroute
