#pragma once
// LZString (pieroxy/lz-string) decompression of the base64 form: what leapjs-playback writes
// into its .json.lz files (LZString 1.3.3 compressToBase64; the 1.4 form decodes the same).

#include <optional>
#include <string>
#include <string_view>

namespace handson {

/// The UTF-8 text that `compressToBase64` turned into `base64`, or nothing when the input is
/// not such a stream (a character outside the alphabet, a bad code, no end marker).
/// Whitespace is ignored.
std::optional<std::string> lzStringDecompressFromBase64(std::string_view base64);

}  // namespace handson
