// Reading a certificate strictly: a regular file of bounded size, JSON or
// its CBOR twin, with no duplicate keys and bounded nesting. Anything
// else is refused before a single number is looked at (docs/certificate.md,
// "Reading").
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace check {

// The file is not a certificate this checker can read (exit 2).
struct Unreadable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The largest certificate read (a pave certificate of the Orthoglide at
// accuracy 0.01 is 34 MB of JSON), and the deepest nesting of arrays and
// objects (a certificate nests 6 deep).
constexpr std::size_t kMaxCertificateBytes = std::size_t{512} << 20;
constexpr std::size_t kMaxDepth = 32;

// Text from the file as it may appear in a message: control bytes escaped
// (\x1b, not an escape sequence for the terminal), cut after `max` bytes.
std::string printable(const std::string& s, std::size_t max = 60);

// The certificate at `path`: JSON when its first non-blank byte is '{',
// else CBOR. Throws Unreadable for a path that is not a regular file, a
// file over kMaxCertificateBytes, a parse error, a duplicate key, a CBOR
// byte string or nesting deeper than kMaxDepth.
nlohmann::json read_certificate(const std::string& path);

// The same from bytes already read (for the tests).
nlohmann::json parse_certificate(const std::string& bytes);

}  // namespace check
