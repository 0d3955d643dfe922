#pragma once
// The input files a stage has open right now, for the one line a stage ended by its time
// limit or a signal leaves (pipeline/stage/stage_guard.hpp): "while reading map.nc" tells an
// operator which file hung the library, since a hang inside HDF5 says nothing itself.
#include <filesystem>
#include <string>

namespace tideplan {

void note_input_opened(const std::filesystem::path& file);
void note_input_closed(const std::filesystem::path& file);
// The most recently opened of the files still open, "" when none.
std::string input_being_read();

}  // namespace tideplan
