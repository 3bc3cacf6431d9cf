#include "coupler/channel/message_codec.hpp"

#include <cmath>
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
