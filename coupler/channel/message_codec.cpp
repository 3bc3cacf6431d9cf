#include "coupler/channel/message_codec.hpp"

#include <cstring>
#include <stdexcept>

namespace fsci::coupler::codec
{
  namespace
  {
    constexpr char magic[8]   = {'F', 'S', 'C', 'I', 'M', 'S', 'G', '\0'};
    constexpr char trailer[4] = {'E', 'N', 'D', 'M'};
    constexpr std::uint32_t byte_order_mark = 0x01020304u;
    constexpr std::size_t   header_bytes    = 8 + 4 + 4 + 8 + 8 + 8 + 4 + 4 + 8;

    class Writer
    {
    public:
      explicit Writer(std::vector<char> &bytes)
          : bytes(bytes)
      {
      }

      void
      raw(const void *data, const std::size_t size)
      {
        const char *begin = static_cast<const char *>(data);
        bytes.insert(bytes.end(), begin, begin + size);
      }

      template <typename T>
      void
      value(const T value)
      {
        raw(&value, sizeof(T));
      }

      void
      text(const std::string &text)
      {
        value<std::uint64_t>(text.size());
        raw(text.data(), text.size());
      }

      template <typename T>
      void
      array(const std::vector<T> &values)
      {
        value<std::uint64_t>(values.size());
        raw(values.data(), values.size() * sizeof(T));
      }

    private:
      std::vector<char> &bytes;
    };

    class Reader
    {
    public:
      Reader(const std::vector<char> &bytes, const std::string &source)
          : bytes(bytes)
          , source(source)
      {
      }

      void
      raw(void *data, const std::size_t size)
      {
        if (size > bytes.size() - position)
          fail("it ends early");
        std::memcpy(data, bytes.data() + position, size);
        position += size;
      }

      template <typename T>
      T
      value()
      {
        T value;
        raw(&value, sizeof(T));
        return value;
      }

      std::string
      text()
      {
        std::string text(length(1), '\0');
        raw(text.data(), text.size());
        return text;
      }

      template <typename T>
      std::vector<T>
      array()
      {
        std::vector<T> values(length(sizeof(T)));
        raw(values.data(), values.size() * sizeof(T));
        return values;
      }

      std::size_t
      remaining() const
      {
        return bytes.size() - position;
      }

      [[noreturn]] void
      fail(const std::string &why) const
      {
        throw std::runtime_error("coupler: " + source +
                                 " is not a coupler message: " + why);
      }

    private:
      // A length read from the bytes, checked against what is left, so that a
      // corrupt length cannot allocate more than the message holds.
      std::size_t
      length(const std::size_t element_size)
      {
        const auto count = value<std::uint64_t>();
        if (count > remaining() / element_size)
          fail("a length exceeds its size");
        return count;
      }

      const std::vector<char> &bytes;
      const std::string       &source;
      std::size_t              position = 0;
    };
  } // namespace

  namespace
  {
    std::size_t
    encoded_size(const Message &message)
    {
      std::size_t size =
        header_bytes + 8 + message.kind.size() + 3 * 8 + sizeof(trailer);
      for (const auto &[name, values] : message.reals)
        size += 16 + name.size() + values.size() * sizeof(double);
      for (const auto &[name, values] : message.integers)
        size += 16 + name.size() + values.size() * sizeof(std::int64_t);
      for (const auto &[name, text] : message.texts)
        size += 16 + name.size() + text.size();
      return size;
    }
  } // namespace

  std::vector<char>
  encode(const Message &message, const Envelope &envelope)
  {
    std::vector<char> bytes;
    bytes.reserve(encoded_size(message));
    Writer writer(bytes);
    writer.raw(magic, sizeof(magic));
    writer.value<std::uint32_t>(format_version);
    writer.value<std::uint32_t>(byte_order_mark);
    writer.value<std::uint64_t>(envelope.session);
    writer.value<std::uint64_t>(envelope.sequence);
    writer.value<std::int64_t>(message.step);
    writer.value<std::int32_t>(message.iteration);
    writer.value<std::uint32_t>(0);
    const std::size_t payload_size_offset = bytes.size();
    writer.value<std::uint64_t>(0);

    writer.text(message.kind);
    writer.value<std::uint64_t>(message.reals.size());
    for (const auto &[name, values] : message.reals)
      {
        writer.text(name);
        writer.array(values);
      }
    writer.value<std::uint64_t>(message.integers.size());
    for (const auto &[name, values] : message.integers)
      {
        writer.text(name);
        writer.array(values);
      }
    writer.value<std::uint64_t>(message.texts.size());
    for (const auto &[name, text] : message.texts)
      {
        writer.text(name);
        writer.text(text);
      }
    const std::uint64_t payload_size = bytes.size() - header_bytes;
    std::memcpy(bytes.data() + payload_size_offset,
                &payload_size,
                sizeof(payload_size));
    writer.raw(trailer, sizeof(trailer));
    return bytes;
  }

  Message
  decode(const std::vector<char> &bytes,
         Envelope                &envelope,
         const std::string       &source)
  {
    Reader reader(bytes, source);
    char   found_magic[sizeof(magic)];
    reader.raw(found_magic, sizeof(found_magic));
    if (std::memcmp(found_magic, magic, sizeof(magic)) != 0)
      reader.fail("wrong magic bytes");
    const auto version = reader.value<std::uint32_t>();
    if (version != format_version)
      reader.fail("format version " + std::to_string(version) +
                  ", this program reads version " +
                  std::to_string(format_version));
    if (reader.value<std::uint32_t>() != byte_order_mark)
      reader.fail("written with another byte order");

    Message message;
    envelope.session  = reader.value<std::uint64_t>();
    envelope.sequence = reader.value<std::uint64_t>();
    message.step      = reader.value<std::int64_t>();
    message.iteration = reader.value<std::int32_t>();
    reader.value<std::uint32_t>();
    const auto payload_bytes = reader.value<std::uint64_t>();
    if (payload_bytes + sizeof(trailer) != reader.remaining())
      reader.fail("its size does not match its header");

    message.kind = reader.text();
    for (auto n = reader.value<std::uint64_t>(); n > 0; --n)
      {
        std::string name    = reader.text();
        message.reals[name] = reader.array<double>();
      }
    for (auto n = reader.value<std::uint64_t>(); n > 0; --n)
      {
        std::string name       = reader.text();
        message.integers[name] = reader.array<std::int64_t>();
      }
    for (auto n = reader.value<std::uint64_t>(); n > 0; --n)
      {
        std::string name    = reader.text();
        message.texts[name] = reader.text();
      }
    char found_trailer[sizeof(trailer)];
    reader.raw(found_trailer, sizeof(found_trailer));
    if (std::memcmp(found_trailer, trailer, sizeof(trailer)) != 0 ||
        reader.remaining() != 0)
      reader.fail("its payload does not end where its header says");
    return message;
  }
} // namespace fsci::coupler::codec
