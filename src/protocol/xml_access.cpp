#include "protocol/xml_access.hpp"

#include <algorithm>
#include <vector>

#include "protocol/number_format.hpp"

namespace tbots::protocol::detail {
namespace {

// Built by appending: GCC 12 at -O3 reports a false -Wrestrict for "'" + std::string(value) + "'".
std::string quoted(std::string_view value) {
  std::string out;
  out.reserve(value.size() + 2);
  out += '\'';
  out += value;
  out += '\'';
  return out;
}

}  // namespace

std::string Locator::where(pugi::xml_node node, std::string_view attribute) const {
  std::vector<std::string_view> names;
  for (pugi::xml_node n = node; n && n.type() == pugi::node_element; n = n.parent()) {
    names.emplace_back(n.name());
  }
  // In files the root is implied ("Wall/Corner@X"), unless the root itself is meant ("Lab@Width").
  if (file_mode_ && names.size() > 1) names.pop_back();
  std::string path;
  for (auto it = names.rbegin(); it != names.rend(); ++it) {
    if (!path.empty()) path += '/';
    path += *it;
  }
  if (!attribute.empty()) {
    path += '@';
    path += attribute;
  }
  if (!file_mode_) return path;
  return at_offset(node.offset_debug()) + ": " + path;
}

Error Locator::error(pugi::xml_node node, std::string_view attribute, std::string what) const {
  return Error{where(node, attribute), std::move(what)};
}

std::string Locator::at_offset(std::ptrdiff_t offset) const {
  if (!file_mode_) return "byte " + std::to_string(offset);
  const auto end = static_cast<std::size_t>(
      std::clamp<std::ptrdiff_t>(offset, 0, static_cast<std::ptrdiff_t>(text_.size())));
  const auto line = 1 + std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(end), '\n');
  return file_ + ":" + std::to_string(line);
}

Status parse_document(pugi::xml_document& doc, std::string_view text, unsigned flags,
                      const Locator& locator) {
  // Fragment mode keeps text outside the root as nodes, so that "<A/>junk" can be refused like the
  // official (Qt) reader does; pugixml alone would drop it silently.
  const pugi::xml_parse_result parsed =
      doc.load_buffer(text.data(), text.size(), flags | pugi::parse_fragment, pugi::encoding_utf8);
  if (!parsed) {
    return Error{locator.at_offset(parsed.offset), std::string("malformed XML: ") + parsed.description()};
  }
  int elements = 0;
  for (pugi::xml_node child : doc.children()) {
    if (child.type() == pugi::node_element) {
      ++elements;
    } else if (is_text(child) && !is_blank_text(child)) {
      return Error{locator.at_offset(child.offset_debug()), "malformed XML: text outside the root element"};
    }
  }
  if (elements == 0) return Error{locator.at_offset(0), "malformed XML: no element"};
  if (elements > 1) return Error{locator.at_offset(0), "malformed XML: more than one root element"};
  return ok_status();
}

pugi::xml_node root_element(const pugi::xml_document& doc) {
  for (pugi::xml_node child : doc.children()) {
    if (child.type() == pugi::node_element) return child;
  }
  return {};
}

bool is_text(pugi::xml_node node) {
  return node.type() == pugi::node_pcdata || node.type() == pugi::node_cdata;
}

bool is_blank_text(pugi::xml_node node) {
  if (node.type() != pugi::node_pcdata) return false;
  const std::string_view v = node.value();
  return v.find_first_not_of(" \t\r\n") == std::string_view::npos;
}

Result<std::string> text_content(pugi::xml_node node, const Locator& locator) {
  std::string text;
  for (pugi::xml_node child : node.children()) {
    if (is_text(child)) {
      text += child.value();
    } else if (child.type() == pugi::node_element) {
      return locator.error(child, {}, "unexpected element inside " + std::string(node.name()));
    }
  }
  return text;
}

Result<std::string> required_string(pugi::xml_node node, const char* name, const Locator& locator) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return locator.error(node, name, "missing attribute");
  return std::string(a.value());
}

Result<double> required_number(pugi::xml_node node, const char* name, const Locator& locator) {
  auto v = optional_number(node, name, locator);
  if (!v.ok()) return v.error();
  if (!v->has_value()) return locator.error(node, name, "missing attribute");
  return **v;
}

Result<std::optional<double>> optional_number(pugi::xml_node node, const char* name, const Locator& locator) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return std::optional<double>{};
  const auto v = parse_number(a.value());
  if (!v) return locator.error(node, name, "not a number: " + quoted(a.value()));
  return std::optional<double>{*v};
}

Result<long long> required_integer(pugi::xml_node node, const char* name, long long min, long long max,
                                   const Locator& locator) {
  auto v = optional_integer(node, name, min, max, locator);
  if (!v.ok()) return v.error();
  if (!v->has_value()) return locator.error(node, name, "missing attribute");
  return **v;
}

Result<std::optional<long long>> optional_integer(pugi::xml_node node, const char* name, long long min,
                                                  long long max, const Locator& locator) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return std::optional<long long>{};
  const auto v = parse_integer(a.value());
  if (!v) return locator.error(node, name, "not an integer: " + quoted(a.value()));
  if (*v < min || *v > max) {
    return locator.error(
        node, name,
        "out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]: " + quoted(a.value()));
  }
  return std::optional<long long>{*v};
}

Result<bool> required_flag(pugi::xml_node node, const char* name, const char* yes_text, const char* no_text,
                           const Locator& locator) {
  auto v = optional_flag(node, name, yes_text, no_text, locator);
  if (!v.ok()) return v.error();
  if (!v->has_value()) return locator.error(node, name, "missing attribute");
  return **v;
}

Result<std::optional<bool>> optional_flag(pugi::xml_node node, const char* name, const char* yes_text,
                                          const char* no_text, const Locator& locator) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return std::optional<bool>{};
  const std::string_view v = a.value();
  if (v == yes_text) return std::optional<bool>{true};
  if (v == no_text) return std::optional<bool>{false};
  return locator.error(node, name,
                       std::string("expected ") + yes_text + " or " + no_text + ", got " + quoted(v));
}

Status only_attributes(pugi::xml_node node, std::initializer_list<std::string_view> allowed,
                       const Locator& locator) {
  for (pugi::xml_attribute a : node.attributes()) {
    if (std::find(allowed.begin(), allowed.end(), std::string_view(a.name())) == allowed.end()) {
      return locator.error(node, a.name(), "unknown attribute");
    }
  }
  return ok_status();
}

std::string escape_attribute(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      // A reader turns raw tabs and line breaks in an attribute into blanks (XML attribute-value
      // normalisation); references keep them (found by measures_fuzz: a Grid path with a tab).
      case '\t':
        out += "&#9;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      default:
        out += c;
        break;
    }
  }
  return out;
}

}  // namespace tbots::protocol::detail
