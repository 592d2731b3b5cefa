// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <stdexcept>
#include <string>

namespace qv {

// A JSON document that parses but does not say what we need; the message
// names the field ("camera.q_rot: expected 4 numbers").
class JsonFieldError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace qv
