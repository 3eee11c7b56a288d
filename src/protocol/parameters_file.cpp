// Parameters files (PROTOCOL.md 8.3): a subset of the Reply's attributes overlaying the current values.
#include "protocol/file_text.hpp"
#include "protocol/parameters_xml.hpp"
#include "protocol/xml_access.hpp"
#include "tbots/protocol/lab_files.hpp"

namespace tbots::protocol {

Result<SimParameters> parse_parameters(std::string_view text, std::string_view file_name,
                                       const SimParameters& base) {
  const detail::Locator locator{std::string(file_name), text};
  pugi::xml_document doc;
  const Status parsed = detail::parse_document(doc, text, pugi::parse_default, locator);
  if (!parsed.ok()) return parsed.error();
  const pugi::xml_node root = detail::root_element(doc);
  if (std::string_view(root.name()) != "Parameters") {
    return locator.error(root, {},
                         "the root element must be Parameters, not '" + std::string(root.name()) + "'");
  }
  for (pugi::xml_node child : root.children()) {
    if (child.type() == pugi::node_element) return locator.error(child, {}, "not allowed in Parameters");
    if (detail::is_text(child) && !detail::is_blank_text(child)) {
      return locator.error(root, {}, "unexpected text");
    }
  }
  SimParameters p = base;
  const Status read = detail::read_parameters(root, detail::ParametersDialect::File, locator, p);
  if (!read.ok()) return read.error();
  const Status valid = p.validate();
  if (!valid.ok()) return locator.error(root, valid.error().where, valid.error().what);
  return p;
}

Result<SimParameters> load_parameters(const std::string& path, const SimParameters& base) {
  auto text = detail::read_file_text(path);
  if (!text.ok()) return text.error();
  return parse_parameters(*text, path, base);
}

}  // namespace tbots::protocol
