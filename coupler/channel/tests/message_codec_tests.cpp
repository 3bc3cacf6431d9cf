#include "coupler/channel/message_codec.hpp"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>

using namespace fsci::coupler;

namespace
{
  Message
  sample_message()
  {
    Message message;
    message.kind                = "state";
    message.step                = 12;
    message.iteration           = 4;
    message.reals["velocities"] = {-0.0, 1e-310, std::nan("7"), 2.5};
    message.reals["empty"]      = {};
    message.integers["nodes"]   = {std::numeric_limits<std::int64_t>::min(), 3};
    message.texts["reason"]     = "a line with spaces\tand a tab";
    return message;
  }
} // namespace

TEST(MessageCodec, RoundTripKeepsEveryBitAndTheEnvelope)
{
  const Message   message = sample_message();
  const auto      bytes   = codec::encode(message, {42, 7});
  codec::Envelope envelope;
  const Message   decoded = codec::decode(bytes, envelope, "test");
  EXPECT_EQ(decoded, message);
  EXPECT_EQ(envelope.session, 42u);
  EXPECT_EQ(envelope.sequence, 7u);
  // NaN != NaN as a double, but the comparison is bitwise; a changed sign of
  // zero is a different message.
  Message other                = message;
  other.reals["velocities"][0] = 0.0;
  EXPECT_NE(other, message);
}

TEST(MessageCodec, TruncatedOrAlteredBytesAreRejectedNamingTheSource)
{
  const auto      bytes = codec::encode(sample_message(), {1, 1});
  codec::Envelope envelope;
  for (const std::size_t size :
       {std::size_t(0), std::size_t(10), bytes.size() / 2, bytes.size() - 1})
    {
      const std::vector<char> truncated(bytes.begin(), bytes.begin() + size);
      try
        {
          codec::decode(truncated, envelope, "file x.msg");
          FAIL() << "accepted " << size << " of " << bytes.size() << " bytes";
        }
      catch (const std::runtime_error &error)
        {
          EXPECT_NE(std::string(error.what()).find("file x.msg"),
                    std::string::npos)
            << error.what();
        }
    }
  auto other_version = bytes;
  other_version[8]   = 9;
  EXPECT_THROW(codec::decode(other_version, envelope, "v"), std::runtime_error);
}

TEST(MessageCodec, HeadAndDataSpansAreTheWholeMessage)
{
  // The transports send the head and then the arrays from data_spans(): the
  // same bytes as encode(), without the trailer.
  Message           message = sample_message();
  const auto        head    = codec::encode_head(message, {3, 4});
  const auto        whole   = codec::encode(message, {3, 4});
  std::vector<char> pieces  = head;
  for (const codec::Span &span : codec::data_spans(message))
    pieces.insert(pieces.end(), span.data, span.data + span.bytes);
  pieces.insert(pieces.end(),
                codec::trailer,
                codec::trailer + sizeof(codec::trailer));
  EXPECT_EQ(pieces, whole);

  // decode_head sizes every array, ready to be read into.
  codec::Envelope envelope;
  Message         sized = codec::decode_head(head, envelope, "head");
  EXPECT_EQ(sized.reals.at("velocities").size(), 4u);
  EXPECT_EQ(sized.reals.at("empty").size(), 0u);
  EXPECT_EQ(sized.integers.at("nodes").size(), 2u);
  EXPECT_EQ(sized.texts, message.texts);
  EXPECT_EQ(envelope.sequence, 4u);

  // An array count beyond the data that the prefix announces is rejected
  // before anything is allocated for it.
  auto                corrupt           = head;
  const std::size_t   data_bytes_offset = codec::prefix_bytes - 8;
  const std::uint64_t too_little        = 8;
  std::memcpy(corrupt.data() + data_bytes_offset, &too_little, 8);
  EXPECT_THROW(codec::decode_head(corrupt, envelope, "head"),
               std::runtime_error);
}