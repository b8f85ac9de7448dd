// On both of SimSpark's ports every message is framed by its length: 4 bytes, big-endian, then
// the payload. A TCP read may end anywhere, so frames are collected from the bytes as they come.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace skillforge::simspark {

// A frame larger than this is a broken stream, not a message (a full monitor state is ~40 kB).
inline constexpr std::uint32_t kMaxFrameBytes = 16u << 20;

std::string encodeFrame(std::string_view payload);

class FrameDecoder {
 public:
  // Appends bytes as they were read.
  void feed(const char* data, std::size_t size);
  // The next whole payload, if one has arrived. Throws ProtocolError for a length over
  // kMaxFrameBytes (the stream is out of step).
  std::optional<std::string> next();
  // Bytes of an incomplete frame still waiting.
  std::size_t pending() const { return buffer_.size(); }

 private:
  std::string buffer_;
};

}  // namespace skillforge::simspark
