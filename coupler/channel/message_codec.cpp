#include "coupler/channel/message_codec.hpp"

#include <cstring>
#include <stdexcept>

namespace fsci::coupler::codec
{
  namespace
  {
    constexpr char magic[8] = {'F', 'S', 'C', 'I', 'M', 'S', 'G', '\0'};
    constexpr std::uint32_t byte_order_mark = 0x01020304u;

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

    private:
      std::vector<char> &bytes;
    };

    class Reader
    {
    public:
      Reader(const char        *data,
             const std::size_t  size,
             const std::string &source)
          : data(data)
          , size(size)
          , source(source)
      {
      }

      void
      raw(void *destination, const std::size_t bytes)
      {
        if (bytes > remaining())
          fail("it ends early");
        std::memcpy(destination, data + position, bytes);
        position += bytes;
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
        const auto length = value<std::uint64_t>();
        if (length > remaining())
          fail("a text is longer than the message");
        std::string text(length, '\0');
        raw(text.data(), text.size());
        return text;
      }

      std::size_t
      remaining() const
      {
        return size - position;
      }

      [[noreturn]] void
      fail(const std::string &why) const
      {
        throw std::runtime_error("coupler: " + source +
                                 " is not a coupler message: " + why);
      }

    private:
      const char        *data;
      std::size_t        size;
      const std::string &source;
      std::size_t        position = 0;
    };

    template <typename T>
    std::uint64_t
    data_bytes_of(const std::map<std::string, std::vector<T>> &arrays)
    {
      std::uint64_t bytes = 0;
      for (const auto &[name, values] : arrays)
        bytes += values.size() * sizeof(T);
      return bytes;
    }

    template <typename MessageType>
    std::vector<Span>
    spans_of(MessageType &message)
    {
      std::vector<Span> spans;
      for (auto &[name, values] : message.reals)
        if (!values.empty())
          spans.push_back(
            {const_cast<char *>(reinterpret_cast<const char *>(values.data())),
             values.size() * sizeof(double)});
      for (auto &[name, values] : message.integers)
        if (!values.empty())
          spans.push_back(
            {const_cast<char *>(reinterpret_cast<const char *>(values.data())),
             values.size() * sizeof(std::int64_t)});
      return spans;
    }

    // An array length read from a description, checked against the data
    // that the prefix announced, so that a corrupt length cannot allocate
    // more than the message holds.
    std::size_t
    checked_count(Reader           &reader,
                  const std::size_t element_bytes,
                  std::uint64_t    &data_left)
    {
      const auto count = reader.value<std::uint64_t>();
      if (count > data_left / element_bytes)
        reader.fail("its arrays exceed its data size");
      data_left -= count * element_bytes;
      return count;
    }
  } // namespace

  std::vector<char>
  encode_head(const Message &message, const Envelope &envelope)
  {
    std::vector<char> description;
    Writer            describe(description);
    describe.text(message.kind);
    describe.value<std::uint64_t>(message.reals.size());
    for (const auto &[name, values] : message.reals)
      {
        describe.text(name);
        describe.value<std::uint64_t>(values.size());
      }
    describe.value<std::uint64_t>(message.integers.size());
    for (const auto &[name, values] : message.integers)
      {
        describe.text(name);
        describe.value<std::uint64_t>(values.size());
      }
    describe.value<std::uint64_t>(message.texts.size());
    for (const auto &[name, text] : message.texts)
      {
        describe.text(name);
        describe.text(text);
      }

    std::vector<char> head;
    head.reserve(prefix_bytes + description.size());
    Writer writer(head);
    writer.raw(magic, sizeof(magic));
    writer.value<std::uint32_t>(format_version);
    writer.value<std::uint32_t>(byte_order_mark);
    writer.value<std::uint64_t>(envelope.session);
    writer.value<std::uint64_t>(envelope.sequence);
    writer.value<std::int64_t>(message.step);
    writer.value<std::int32_t>(message.iteration);
    writer.value<std::uint32_t>(0);
    writer.value<std::uint64_t>(description.size());
    writer.value<std::uint64_t>(data_bytes_of(message.reals) +
                                data_bytes_of(message.integers));
    writer.raw(description.data(), description.size());
    return head;
  }

  Sizes
  decode_prefix(const char *prefix, const std::string &source)
  {
    Reader reader(prefix, prefix_bytes, source);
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
    Reader sizes(prefix + prefix_bytes - 16, 16, source);
    Sizes  result;
    result.description_bytes = sizes.value<std::uint64_t>();
    result.data_bytes        = sizes.value<std::uint64_t>();
    return result;
  }

  Message
  decode_head(const std::vector<char> &head,
              Envelope                &envelope,
              const std::string       &source)
  {
    if (head.size() < prefix_bytes)
      Reader(head.data(), head.size(), source).fail("it ends early");
    const Sizes sizes = decode_prefix(head.data(), source);
    Reader      reader(head.data(), head.size(), source);
    if (sizes.description_bytes != head.size() - prefix_bytes)
      reader.fail("its head is not the size its prefix says");
    char skipped[16];
    reader.raw(skipped, 16); // magic, version, byte-order mark

    Message message;
    envelope.session  = reader.value<std::uint64_t>();
    envelope.sequence = reader.value<std::uint64_t>();
    message.step      = reader.value<std::int64_t>();
    message.iteration = reader.value<std::int32_t>();
    reader.value<std::uint32_t>();
    reader.value<std::uint64_t>();
    std::uint64_t data_left = reader.value<std::uint64_t>();

    message.kind = reader.text();
    for (auto n = reader.value<std::uint64_t>(); n > 0; --n)
      {
        std::string name = reader.text();
        message.reals[name].resize(
          checked_count(reader, sizeof(double), data_left));
      }
    for (auto n = reader.value<std::uint64_t>(); n > 0; --n)
      {
        std::string name = reader.text();
        message.integers[name].resize(
          checked_count(reader, sizeof(std::int64_t), data_left));
      }
    for (auto n = reader.value<std::uint64_t>(); n > 0; --n)
      {
        std::string name    = reader.text();
        message.texts[name] = reader.text();
      }
    if (data_left != 0 || reader.remaining() != 0)
      reader.fail("its description does not match its sizes");
    return message;
  }

  std::vector<Span>
  data_spans(Message &message)
  {
    return spans_of(message);
  }

  std::vector<Span>
  data_spans(const Message &message)
  {
    return spans_of(message);
  }

  std::vector<char>
  encode(const Message &message, const Envelope &envelope)
  {
    std::vector<char> bytes = encode_head(message, envelope);
    for (const Span &span : data_spans(message))
      bytes.insert(bytes.end(), span.data, span.data + span.bytes);
    bytes.insert(bytes.end(), trailer, trailer + sizeof(trailer));
    return bytes;
  }

  Message
  decode(const std::vector<char> &bytes,
         Envelope                &envelope,
         const std::string       &source)
  {
    Reader reader(bytes.data(), bytes.size(), source);
    if (bytes.size() < prefix_bytes)
      reader.fail("it ends early");
    const Sizes sizes = decode_prefix(bytes.data(), source);
    if (sizes.description_bytes > bytes.size() - prefix_bytes ||
        sizes.data_bytes + sizeof(trailer) !=
          bytes.size() - prefix_bytes - sizes.description_bytes)
      reader.fail("its size does not match its prefix");
    const std::size_t head_bytes = prefix_bytes + sizes.description_bytes;
    Message           message =
      decode_head(std::vector<char>(bytes.begin(), bytes.begin() + head_bytes),
                  envelope,
                  source);
    std::size_t position = head_bytes;
    for (const Span &span : data_spans(message))
      {
        std::memcpy(span.data, bytes.data() + position, span.bytes);
        position += span.bytes;
      }
    if (std::memcmp(bytes.data() + position, trailer, sizeof(trailer)) != 0)
      reader.fail("it does not end with its trailer");
    return message;
  }
} // namespace fsci::coupler::codec
