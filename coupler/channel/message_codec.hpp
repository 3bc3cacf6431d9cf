#ifndef FSCI_COUPLER_CHANNEL_MESSAGE_CODEC_HPP
#define FSCI_COUPLER_CHANNEL_MESSAGE_CODEC_HPP

// The one binary form of a Message, shared by both transports (a file's
// content, or the payload of the MPI messages), so that both carry the same
// bits. Layout (native byte order, checked by a byte-order mark):
//   "FSCIMSG\0"  u32 version  u32 0x01020304  u64 session  u64 sequence
//   i64 step  i32 iteration  u32 0  u64 payload bytes
//   payload: kind, then the reals, integers and texts maps, each a u64
//   count of (name, value) entries; strings and arrays are a u64 length and
//   the elements. Trailer "ENDM" detects a truncated message.

#include "coupler/channel/channel.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace fsci::coupler::codec
{
  constexpr std::uint32_t format_version = 1;

  /** Who sent an encoded message and where it is in the sender's stream. */
  struct Envelope
  {
    /** Random per Channel::open of the sender: tells runs apart. */
    std::uint64_t session = 0;
    /** 1 for the first message of a sender. */
    std::uint64_t sequence = 0;
  };

  std::vector<char>
  encode(const Message &, const Envelope &);

  /**
   * Throws std::runtime_error naming `source` if the bytes are not a
   * complete message of this format version.
   */
  Message
  decode(const std::vector<char> &bytes,
         Envelope                &envelope,
         const std::string       &source);
} // namespace fsci::coupler::codec

#endif
