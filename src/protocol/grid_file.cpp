// Grid files (PROTOCOL.md 8.2): the robots' start poses, slot k at positions[k-1].
#include "protocol/file_text.hpp"
#include "protocol/xml_access.hpp"
#include "tbots/protocol/lab_files.hpp"

namespace tbots::protocol {
namespace {

using detail::Locator;

Status read_position(pugi::xml_node node, const Locator& locator, Grid& grid) {
  Status s = detail::only_attributes(node, {"X", "Y", "Dir"}, locator);
  if (!s.ok()) return s;
  auto x = detail::required_number(node, "X", locator);
  if (!x.ok()) return x.error();
  auto y = detail::required_number(node, "Y", locator);
  if (!y.ok()) return y.error();
  auto dir = detail::optional_number(node, "Dir", locator);
  if (!dir.ok()) return dir.error();
  // Dir is kept unwrapped (e.g. 225), as the official loader does.
  grid.positions.push_back(GridPosition{{*x, *y}, dir->value_or(0.0)});
  for (pugi::xml_node child : node.children()) {
    if (child.type() == pugi::node_element) return locator.error(child, {}, "not allowed here");
    if (detail::is_text(child) && !detail::is_blank_text(child)) {
      return locator.error(node, {}, "unexpected text");
    }
  }
  return ok_status();
}

}  // namespace

Result<Grid> parse_grid(std::string_view text, std::string_view file_name) {
  const Locator locator{std::string(file_name), text};
  pugi::xml_document doc;
  const Status parsed = detail::parse_document(doc, text, pugi::parse_default, locator);
  if (!parsed.ok()) return parsed.error();
  const pugi::xml_node root = detail::root_element(doc);
  if (std::string_view(root.name()) != "Grid") {
    return locator.error(root, {}, "the root element must be Grid, not '" + std::string(root.name()) + "'");
  }
  Status s = detail::only_attributes(root, {}, locator);
  if (!s.ok()) return s.error();
  Grid grid;
  for (pugi::xml_node child : root.children()) {
    if (child.type() == pugi::node_element) {
      if (std::string_view(child.name()) != "Position") {
        return locator.error(child, {}, "unknown element in a Grid");
      }
      s = read_position(child, locator, grid);
      if (!s.ok()) return s.error();
    } else if (detail::is_text(child) && !detail::is_blank_text(child)) {
      return locator.error(root, {}, "unexpected text");
    }
  }
  // With no position the official simulator refuses every robot.
  if (grid.positions.empty()) return locator.error(root, {}, "a Grid needs at least one Position");
  return grid;
}

Result<Grid> load_grid(const std::string& path) {
  auto text = detail::read_file_text(path);
  if (!text.ok()) return text.error();
  return parse_grid(*text, path);
}

}  // namespace tbots::protocol
