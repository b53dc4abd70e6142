#pragma once
// Text from users (file names, expressions, keys) made safe for one line of a
// terminal or a Python str: the form every error message is shown in.

#include <string>

namespace formation {

/// `s` with each control character and each byte that does not start a
/// well-formed UTF-8 sequence (lead byte and its continuation bytes) replaced
/// by \xNN (two lowercase hex digits); everything else unchanged. The result
/// is valid UTF-8 and has no line break.
std::string printableLine(const std::string& s);

}  // namespace formation
