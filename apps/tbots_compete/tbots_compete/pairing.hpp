#pragma once
// Which lab goes with which grid: explicit LAB GRID pairs, folders (XLab.xml + XGrid.xml, X-lab.xml +
// X-grd.xml or X-grid.xml, recursively) and pairs files (one "LAB GRID [NAME]" per line).
#include <string>
#include <string_view>
#include <vector>

#include "tbots/core/result.hpp"

namespace tbots::compete {

/// One maze of a competition.
struct MazeFiles {
  std::string name;  ///< unique within a run; the run folder's sub-folder
  std::string lab;   ///< path
  std::string grid;  ///< path
  bool operator==(const MazeFiles&) const = default;
};

/// Grid file names that may belong to a lab file name ("Leg1Lab.xml" -> "Leg1Grid.xml", "m1-lab.xml" ->
/// "m1-grd.xml" / "m1-grid.xml"); empty if the name has no "lab" in its stem or does not end in .xml.
std::vector<std::string> grid_names_for(std::string_view lab_file_name);

/// The maze name of a lab file name: its stem without the "lab" marker and the separators next to it
/// ("CiberRTSS08_Leg1Lab.xml" -> "CiberRTSS08_Leg1", "Ciber2011-final-lab.xml" -> "Ciber2011-final").
/// Empty if nothing is left ("lab.xml").
std::string maze_name(std::string_view lab_file_name);

/// Pairs of one folder's file names.
struct FolderPairs {
  struct Pair {
    std::string lab;
    std::string grid;
  };
  std::vector<Pair> pairs;            ///< by lab name
  std::vector<std::string> unpaired;  ///< .xml files that are neither a paired lab nor a paired grid
};

/// Pairs the names of the files of one folder (pure; case-sensitive file names, case-insensitive marker).
FolderPairs pair_file_names(std::vector<std::string> names);

/// Parses a pairs file: "LAB GRID [NAME]" per line, '#' starts a comment; relative paths are taken
/// relative to base_dir. Error "file:line: why" for a line with one or more than three words.
Result<std::vector<MazeFiles>> parse_pairs_file(std::string_view text, std::string_view file_name,
                                                const std::string& base_dir);

/// The mazes of the command-line inputs: two consecutive .xml files are LAB GRID, a folder is searched
/// recursively, any other file is a pairs file. Names are made unique ("-2", "-3", ...). Unpaired files
/// found in folders are appended to `warnings`. Error when an input does not exist, an .xml file has no
/// partner, or nothing was found.
Result<std::vector<MazeFiles>> collect_mazes(const std::vector<std::string>& inputs,
                                             std::vector<std::string>& warnings);

}  // namespace tbots::compete
