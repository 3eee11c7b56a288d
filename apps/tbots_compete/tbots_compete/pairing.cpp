#include "tbots_compete/pairing.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

namespace tbots::compete {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool ends_with_xml(std::string_view name) {
  return name.size() > 4 && lower(name.substr(name.size() - 4)) == ".xml";
}

// Position of the last "lab" in the stem (case-insensitive), npos if none.
std::size_t lab_marker(std::string_view stem) {
  return lower(stem).rfind("lab");
}

// `word` spelled in the case style of `model` ("Lab" -> "Grid", "LAB" -> "GRID", "lab" -> "grid").
std::string same_case(std::string_view model, std::string_view word) {
  std::string out = lower(word);
  const bool all_upper =
      std::all_of(model.begin(), model.end(), [](unsigned char c) { return std::isupper(c) != 0; });
  if (all_upper) {
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  } else if (!model.empty() && std::isupper(static_cast<unsigned char>(model[0])) != 0) {
    out[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[0])));
  }
  return out;
}

bool is_separator(char c) {
  return c == '-' || c == '_' || c == '.' || c == ' ';
}

bool looks_like_grid(std::string_view name) {
  const std::string l = lower(name);
  return l.find("grid") != std::string::npos || l.find("grd") != std::string::npos;
}

std::string trim(std::string_view s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const std::size_t e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

std::string resolve(const std::string& base_dir, const std::string& p) {
  const fs::path path(p);
  if (path.is_absolute() || base_dir.empty()) return path.lexically_normal().string();
  return (fs::path(base_dir) / path).lexically_normal().string();
}

std::string name_or_folder(const fs::path& lab) {
  std::string n = maze_name(lab.filename().string());
  if (n.empty()) n = lab.parent_path().filename().string();
  return n.empty() ? std::string("maze") : n;
}

void make_unique_names(std::vector<MazeFiles>& mazes) {
  std::map<std::string, int> seen;
  for (MazeFiles& m : mazes) {
    const int n = ++seen[m.name];
    if (n > 1) {
      m.name += '-';
      m.name += std::to_string(n);
    }
  }
}

}  // namespace

std::vector<std::string> grid_names_for(std::string_view lab_file_name) {
  if (!ends_with_xml(lab_file_name)) return {};
  const std::string_view stem = lab_file_name.substr(0, lab_file_name.size() - 4);
  const std::string_view ext = lab_file_name.substr(lab_file_name.size() - 4);
  const std::size_t at = lab_marker(stem);
  if (at == std::string_view::npos) return {};
  const std::string_view marker = stem.substr(at, 3);
  const std::string before(stem.substr(0, at));
  const std::string after(stem.substr(at + 3));
  std::vector<std::string> out;
  out.push_back(before + same_case(marker, "grid") + after + std::string(ext));
  out.push_back(before + same_case(marker, "grd") + after + std::string(ext));
  return out;
}

std::string maze_name(std::string_view lab_file_name) {
  std::string_view stem = lab_file_name;
  if (ends_with_xml(stem)) stem = stem.substr(0, stem.size() - 4);
  const std::size_t at = lab_marker(stem);
  if (at == std::string_view::npos) return std::string(stem);
  std::string before(stem.substr(0, at));
  std::string after(stem.substr(at + 3));
  while (!before.empty() && is_separator(before.back())) before.pop_back();
  while (!after.empty() && is_separator(after.front())) after.erase(after.begin());
  if (before.empty()) return after;
  if (after.empty()) return before;
  return before + "_" + after;
}

FolderPairs pair_file_names(std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  const std::set<std::string> all(names.begin(), names.end());
  std::set<std::string> used;
  FolderPairs out;
  for (const std::string& n : names) {
    if (!ends_with_xml(n) || looks_like_grid(n)) continue;
    for (const std::string& g : grid_names_for(n)) {
      if (all.count(g) != 0U && used.count(g) == 0U) {
        out.pairs.push_back({n, g});
        used.insert(n);
        used.insert(g);
        break;
      }
    }
  }
  for (const std::string& n : names) {
    if (ends_with_xml(n) && used.count(n) == 0U) out.unpaired.push_back(n);
  }
  return out;
}

Result<std::vector<MazeFiles>> parse_pairs_file(std::string_view text, std::string_view file_name,
                                                const std::string& base_dir) {
  std::vector<MazeFiles> out;
  std::istringstream in{std::string(text)};
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    if (trim(line).empty()) continue;
    std::istringstream words(line);
    std::vector<std::string> w{std::istream_iterator<std::string>(words),
                               std::istream_iterator<std::string>()};
    const std::string where = std::string(file_name) + ":" + std::to_string(line_no);
    if (w.size() < 2 || w.size() > 3) return Error{where, "expected \"LAB GRID [NAME]\""};
    MazeFiles m;
    m.lab = resolve(base_dir, w[0]);
    m.grid = resolve(base_dir, w[1]);
    m.name = w.size() == 3 ? w[2] : name_or_folder(m.lab);
    out.push_back(std::move(m));
  }
  return out;
}

Result<std::vector<MazeFiles>> collect_mazes(const std::vector<std::string>& inputs,
                                             std::vector<std::string>& warnings) {
  std::vector<MazeFiles> mazes;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const fs::path p(inputs[i]);
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::map<fs::path, std::vector<std::string>> by_dir;
      for (auto it = fs::recursive_directory_iterator(p, ec); !ec && it != fs::recursive_directory_iterator();
           it.increment(ec)) {
        if (it->is_regular_file(ec))
          by_dir[it->path().parent_path()].push_back(it->path().filename().string());
      }
      if (ec) return Error{inputs[i], "cannot read the folder: " + ec.message()};
      for (const auto& [dir, names] : by_dir) {
        const FolderPairs fp = pair_file_names(names);
        for (const auto& pair : fp.pairs) {
          mazes.push_back(MazeFiles{name_or_folder(dir / pair.lab), (dir / pair.lab).string(),
                                    (dir / pair.grid).string()});
        }
        for (const std::string& u : fp.unpaired) warnings.push_back("no pair for " + (dir / u).string());
      }
      continue;
    }
    if (!fs::is_regular_file(p, ec)) return Error{inputs[i], "no such file or folder"};
    if (ends_with_xml(inputs[i])) {
      if (i + 1 >= inputs.size() || !ends_with_xml(inputs[i + 1])) {
        return Error{inputs[i], "a lab file must be followed by its grid file (LAB GRID)"};
      }
      if (!fs::is_regular_file(inputs[i + 1], ec)) return Error{inputs[i + 1], "no such file"};
      mazes.push_back(MazeFiles{name_or_folder(p), inputs[i], inputs[i + 1]});
      ++i;
      continue;
    }
    std::ifstream in(p);
    if (!in) return Error{inputs[i], "cannot open"};
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto listed = parse_pairs_file(text, inputs[i], p.parent_path().string());
    if (!listed.ok()) return listed.error();
    mazes.insert(mazes.end(), listed->begin(), listed->end());
  }
  if (mazes.empty()) return Error{"", "no lab/grid pair found in the inputs"};
  make_unique_names(mazes);
  return mazes;
}

}  // namespace tbots::compete
