#pragma once
// Minimal reader of JSON-lines files made of flat objects (string / number / true / false / null values),
// enough for the recorded datagrams in shared/recordings. Test support only: errors throw.
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tbots::test {

/// One value of a flat JSON object.
struct JsonScalar {
  enum class Kind { String, Number, Bool, Null };
  Kind kind = Kind::Null;
  std::string text;      ///< String: the decoded bytes; Number: the literal as written
  double number = 0.0;   ///< Number only
  bool boolean = false;  ///< Bool only
};

using JsonObject = std::map<std::string, JsonScalar, std::less<>>;

/// Parses one flat JSON object; throws std::runtime_error on anything else. In strings, \uXXXX escapes
/// (and raw UTF-8) below U+0100 become that single byte, so Latin-1 text written by a JSON encoder comes
/// back byte for byte; higher code points become UTF-8.
JsonObject parse_flat_json_object(std::string_view text);

/// One line of a recording (shared/recordings/README.md).
struct RecordedDatagram {
  double t_ms = 0.0;
  std::string dir;                    ///< "robot->sim", "sim->robot", "viewer->sim", "sim->viewer"
  int robot = 0;                      ///< robot slot asked for; 0 = viewer
  int port = 0;                       ///< simulator-side UDP port
  std::optional<long long> sim_time;  ///< Time of a Measures, else nullopt
  std::string data;                   ///< the raw datagram bytes (Latin-1), trailing NUL included
  std::string note;                   ///< optional remark of the recorder
  int line = 0;                       ///< 1-based line in the file
};

/// Every line of a .jsonl recording; throws std::runtime_error naming file:line on a bad line.
std::vector<RecordedDatagram> read_jsonl(const std::string& path);

}  // namespace tbots::test
