// The registration Reply (PROTOCOL.md 1.4): decode on the robot side, encode (byte-exact) on the simulator
// side.
#include <cassert>

#include "protocol/parameters_xml.hpp"
#include "protocol/xml_access.hpp"
#include "tbots/protocol/codec.hpp"

namespace tbots::protocol {
namespace {

using detail::Locator;

Result<SimParameters> decode_parameters(pugi::xml_node node, const Locator& locator) {
  SimParameters p;
  // The reply says what the simulator uses; every field it writes must be there, so start from defaults
  // only for the ones that the 2014 release does not write (BeaconSensor, CompassSensor, Lab, Grid).
  const Status read = detail::read_parameters(node, detail::ParametersDialect::Reply, locator, p);
  if (!read.ok()) return read.error();
  const Status valid = p.validate();
  if (!valid.ok()) return locator.error(node, valid.error().where, valid.error().what);
  return p;
}

}  // namespace

Result<Reply> decode_reply(std::string_view datagram) {
  const Locator locator;
  pugi::xml_document doc;
  const Status parsed = detail::parse_document(doc, strip_nuls(datagram), pugi::parse_default, locator);
  if (!parsed.ok()) return parsed.error();
  const pugi::xml_node root = detail::root_element(doc);
  if (std::string_view(root.name()) != "Reply") {
    return locator.error(root, {}, "expected a Reply element, got '" + std::string(root.name()) + "'");
  }
  auto status = detail::required_flag(root, "Status", "Ok", "Refused", locator);
  if (!status.ok()) return status.error();

  Reply reply;
  reply.status = *status ? ReplyStatus::Ok : ReplyStatus::Refused;
  pugi::xml_node parameters;
  for (pugi::xml_node child : root.children()) {
    if (child.type() == pugi::node_element) {
      if (std::string_view(child.name()) != "Parameters" || parameters || !*status) {
        return locator.error(child, {},
                             "unexpected element in a " + std::string(*status ? "Ok" : "Refused") + " Reply");
      }
      parameters = child;
    } else if (detail::is_text(child) && !detail::is_blank_text(child)) {
      return locator.error(root, {}, "unexpected text");
    }
  }
  if (reply.status == ReplyStatus::Ok) {
    if (!parameters) return locator.error(root, {}, "Ok Reply without a Parameters element");
    auto p = decode_parameters(parameters, locator);
    if (!p.ok()) return p.error();
    reply.parameters = std::move(p.value());
  }
  return reply;
}

std::string encode_reply(const Reply& reply) {
  switch (reply.status) {
    case ReplyStatus::Refused:
      return "<Reply Status=\"Refused\"></Reply>\n";
    case ReplyStatus::Ok:
      break;
  }
  assert(reply.parameters.has_value() && "an Ok Reply carries the Parameters");
  return "<Reply Status=\"Ok\">\n\t" + detail::write_parameters(*reply.parameters) + "</Reply>\n";
}

}  // namespace tbots::protocol
