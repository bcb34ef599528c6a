#pragma once
// The compact JSON of summary.json and `rbcrheo compare --json`: the writer of
// core/analysis/json_writer.hpp (17 significant digits, non-finite as null, RFC 8259 escapes)
// in compact mode, into a string.
#include <sstream>
#include <string>

#include "core/analysis/json_writer.hpp"

namespace rbc::io {

namespace detail {
struct JsonBuffer {  // constructed before the writer that streams into it
  std::ostringstream out;
};
}  // namespace detail

class JsonWriter : private detail::JsonBuffer, public analysis::JsonWriter {
 public:
  JsonWriter() : detail::JsonBuffer(), analysis::JsonWriter(out, /*pretty=*/false) {}
  std::string str() const { return out.str(); }
};

}  // namespace rbc::io
