#ifndef FSCI_COUPLER_CHANNEL_TESTS_EXCHANGE_MESSAGES_HPP
#define FSCI_COUPLER_CHANNEL_TESTS_EXCHANGE_MESSAGES_HPP

// The messages of the channel tests' exchange and a digest of their bits,
// shared by coupler_channel_peer (which sends and echoes them) and the tests
// (which compute the digest the peers must report over either transport).

#include "coupler/channel/channel.hpp"

#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fsci::coupler::test_support
{
  // FNV-1a over the contents of the messages: equal on both transports iff
  // they carried the same bits.
  class Digest
  {
  public:
    void
    add(const void *data, const std::size_t size)
    {
      const auto *bytes = static_cast<const unsigned char *>(data);
      for (std::size_t i = 0; i < size; ++i)
        hash = (hash ^ bytes[i]) * 1099511628211ull;
    }

    void
    add(const std::string &text)
    {
      add(text.data(), text.size());
      add("\0", 1);
    }

    void
    add(const Message &message)
    {
      add(message.kind);
      add(&message.step, sizeof(message.step));
      add(&message.iteration, sizeof(message.iteration));
      for (const auto &[name, values] : message.reals)
        {
          add(name);
          add(values.data(), values.size() * sizeof(double));
        }
      for (const auto &[name, values] : message.integers)
        {
          add(name);
          add(values.data(), values.size() * sizeof(std::int64_t));
        }
      for (const auto &[name, text] : message.texts)
        {
          add(name);
          add(text);
        }
    }

    std::string
    hex() const
    {
      std::ostringstream text;
      text << std::hex << hash;
      return text.str();
    }

  private:
    std::uint64_t hash = 14695981039346656037ull;
  };

  // The doubles a coupler must carry unchanged: signed zeros, subnormals,
  // infinities, NaNs with payloads, then random bit patterns.
  inline std::vector<double>
  awkward_doubles(const std::size_t count, std::mt19937_64 &random)
  {
    std::vector<double> values           = {0.0,
                                            -0.0,
                                            1.0 / 3.0,
                                            std::numeric_limits<double>::denorm_min(),
                                            -std::numeric_limits<double>::min(),
                                            std::numeric_limits<double>::max(),
                                            std::numeric_limits<double>::infinity(),
                                            -std::numeric_limits<double>::infinity(),
                                            std::numeric_limits<double>::quiet_NaN()};
    const std::uint64_t nan_with_payload = 0x7ff00000deadbeefull;
    double              value;
    std::memcpy(&value, &nan_with_payload, sizeof(value));
    values.push_back(value);
    while (values.size() < count)
      {
        const std::uint64_t bits = random();
        std::memcpy(&value, &bits, sizeof(value));
        values.push_back(value);
      }
    values.resize(count);
    return values;
  }

  inline std::vector<Message>
  test_messages(const unsigned seed)
  {
    std::mt19937_64      random(seed);
    std::vector<Message> messages;

    Message mesh;
    mesh.kind               = "mesh";
    mesh.reals["positions"] = awkward_doubles(3000, random);
    mesh.integers["cells"]  = {0,
                               1,
                               -1,
                               std::numeric_limits<std::int64_t>::min(),
                               std::numeric_limits<std::int64_t>::max()};
    mesh.texts["name"]      = "bar " + std::to_string(seed);
    mesh.texts["empty"]     = "";
    messages.push_back(mesh);

    Message empty_arrays;
    empty_arrays.kind             = "state";
    empty_arrays.step             = 1;
    empty_arrays.iteration        = 2;
    empty_arrays.reals["none"]    = {};
    empty_arrays.integers["none"] = {};
    messages.push_back(empty_arrays);

    Message nothing;
    nothing.kind = "ready";
    nothing.step = -3;
    messages.push_back(nothing);

    Message large;
    large.kind            = "reaction";
    large.step            = 7;
    large.iteration       = 3;
    large.reals["forces"] = awkward_doubles(1000000, random);
    messages.push_back(large);
    return messages;
  }

  /** The message that the exchange sends `repeats` times (1e6 doubles),
   * timing each round trip. */
  inline const std::string repeated_kind = "reaction";

  /** The digest of what the leader of the exchange sends. */
  inline std::string
  exchange_digest(const unsigned seed, const int repeats)
  {
    Digest digest;
    for (const Message &message : test_messages(seed))
      for (int repeat = 0;
           repeat < (message.kind == repeated_kind ? repeats : 1);
           ++repeat)
        digest.add(message);
    return digest.hex();
  }
} // namespace fsci::coupler::test_support

#endif
