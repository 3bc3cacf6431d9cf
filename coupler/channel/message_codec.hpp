#ifndef FSCI_COUPLER_CHANNEL_MESSAGE_CODEC_HPP
#define FSCI_COUPLER_CHANNEL_MESSAGE_CODEC_HPP

// The one binary form of a Message, shared by both transports, so that both
// carry the same bits. It is a head (everything but the array elements)
// followed by the array elements as they lie in memory, so that neither
// transport copies them: a file is written from, and read into, the
// Message's own vectors, and over MPI each array is its own message.
//
// Layout (native byte order, checked by a byte-order mark):
//   prefix: "FSCIMSG\0"  u32 version  u32 0x01020304  u64 session
//           u64 sequence  i64 step  i32 iteration  u32 0
//           u64 description bytes  u64 data bytes
//   description: kind, then the reals, integers and texts maps, each a u64
//           count of entries: (name, u64 element count) for the arrays,
//           (name, text) for the texts; a string is a u64 length and chars
//   data:   the elements of the reals, then of the integers, in map order
//   trailer "ENDM" (files only) detects a truncated file.

#include "coupler/channel/channel.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fsci::coupler::codec
{
  constexpr std::uint32_t format_version = 1;
  /** The fixed part of the head, which tells the sizes of the rest. */
  constexpr std::size_t prefix_bytes = 8 + 4 + 4 + 8 + 8 + 8 + 4 + 4 + 8 + 8;
  constexpr char        trailer[4]   = {'E', 'N', 'D', 'M'};

  /** Who sent an encoded message and where it is in the sender's stream. */
  struct Envelope
  {
    /** Random per Channel::open of the sender: tells runs apart. */
    std::uint64_t session = 0;
    /** 1 for the first message of a sender. */
    std::uint64_t sequence = 0;
  };

  /** A piece of a message's data, in the Message's own memory. */
  struct Span
  {
    char       *data;
    std::size_t bytes;
  };

  /** prefix + description. */
  std::vector<char>
  encode_head(const Message &, const Envelope &);

  /** The sizes that a prefix announces. */
  struct Sizes
  {
    std::uint64_t description_bytes = 0;
    std::uint64_t data_bytes        = 0;
  };

  /**
   * Reads the prefix (the first prefix_bytes of `head`); throws
   * std::runtime_error naming `source` if they are not a prefix of this
   * format version.
   */
  Sizes
  decode_prefix(const char *prefix, const std::string &source);

  /**
   * The message that a complete head describes, with every array sized
   * (zeros) for its data to be read into data_spans().
   */
  Message
  decode_head(const std::vector<char> &head,
              Envelope                &envelope,
              const std::string       &source);

  /** The arrays' elements in the order of the data section. */
  std::vector<Span>
  data_spans(Message &);
  std::vector<Span>
  data_spans(const Message &);

  /** The whole message in one buffer: head, data, trailer. */
  std::vector<char>
  encode(const Message &, const Envelope &);

  /** The inverse of encode; throws std::runtime_error naming `source`. */
  Message
  decode(const std::vector<char> &bytes,
         Envelope                &envelope,
         const std::string       &source);
} // namespace fsci::coupler::codec

#endif
