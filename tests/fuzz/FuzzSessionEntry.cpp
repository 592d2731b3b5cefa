// SPDX-License-Identifier: BSD-3-Clause
// The session parser's fuzz entry point, apart from the others so that
// fuzz_session_parser links quatview_session only: no OpenMesh, no VTK.
#include "FuzzChecks.h"
#include "FuzzEntryPoints.h"
#include "session/JsonError.h"
#include "session/SessionJson.h"

namespace qvfuzz {

Outcome fuzzSessionParser(const std::uint8_t* data, std::size_t size) {
  const std::string source = "fuzz.json";
  qv::Session session;
  try {
    session = qv::sessionFromJson(asText(data, size), source);
  } catch (const qv::SessionError& e) {
    const std::string what = e.what();
    require(startsWith(what, source + ": "),
            "SessionError does not start with the source: " + visible(what));
    return Outcome::Refused;
  } catch (const qv::JsonFieldError&) {
    return Outcome::Refused; // documented too (SessionJson.h wraps it, but either is a clean
                             // refusal)
  }
  // A session the reader accepts is one the writer accepts, and the text is
  // stable from there on (SessionJson.h: doubles keep every bit).
  std::string first;
  try {
    first = qv::sessionToJson(session);
  } catch (const qv::SessionError& e) {
    throw FuzzInvariantError(std::string("a parsed session cannot be written: ") + e.what());
  }
  qv::Session again;
  try {
    again = qv::sessionFromJson(first, "roundtrip.json");
  } catch (const qv::SessionError& e) {
    throw FuzzInvariantError(std::string("a written session does not parse: ") + e.what());
  }
  require(again == session, "a written session parses to a different session");
  require(qv::sessionToJson(again) == first, "writing a session twice gives different text");
  return Outcome::Accepted;
}

} // namespace qvfuzz
