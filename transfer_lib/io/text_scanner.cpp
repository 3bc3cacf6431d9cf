#include "transfer_lib/io/text_scanner.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>
#include <zlib.h>

namespace fsci::transfer::io::internal
{
  namespace
  {
    bool
    ends_with(const std::string &text, const std::string &suffix)
    {
      return text.size() >= suffix.size() &&
             text.compare(text.size() - suffix.size(), suffix.size(), suffix) ==
               0;
    }

    std::string
    read_gzip_file(const std::string &path)
    {
      gzFile file = gzopen(path.c_str(), "rb");
      if (file == nullptr)
        throw InputError(path + ": cannot open the file");
      std::string content;
      std::string buffer(1 << 16, '\0');
      while (true)
        {
          const int n_read =
            gzread(file, buffer.data(), static_cast<unsigned>(buffer.size()));
          if (n_read < 0)
            {
              int         code    = 0;
              std::string message = gzerror(file, &code);
              gzclose(file);
              throw InputError(path +
                               ": the gzip stream is corrupt: " + message);
            }
          if (n_read == 0)
            break;
          content.append(buffer.data(), n_read);
        }
      // A truncated gzip stream reads as a short file without an error code
      // from gzread; gzclose reports it.
      if (gzclose(file) != Z_OK)
        throw InputError(path + ": the gzip stream is truncated or corrupt");
      return content;
    }

    bool
    is_blank(char c)
    {
      return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' ||
             c == '\v';
    }
  } // namespace

  std::string
  read_file_content(const std::string &path)
  {
    if (ends_with(path, ".gz"))
      return read_gzip_file(path);
    std::ifstream file(path, std::ios::binary);
    if (!file)
      throw InputError(path + ": cannot open the file");
    std::ostringstream content;
    content << file.rdbuf();
    if (file.bad())
      throw InputError(path + ": reading the file failed");
    return content.str();
  }

  TextScanner::TextScanner(std::string path, std::string file_content)
      : file_path(std::move(path))
      , content(std::move(file_content))
  {
  }

  void
  TextScanner::skip_whitespace(bool skip_comments)
  {
    while (!at_end())
      {
        const char c = content[cursor];
        if (is_blank(c))
          ++cursor;
        else if (skip_comments && c == '/' && cursor + 1 < content.size() &&
                 content[cursor + 1] == '/')
          {
            const std::size_t end = content.find('\n', cursor);
            cursor = end == std::string::npos ? content.size() : end + 1;
          }
        else if (skip_comments && c == '/' && cursor + 1 < content.size() &&
                 content[cursor + 1] == '*')
          {
            const std::size_t end = content.find("*/", cursor + 2);
            if (end == std::string::npos)
              fail("a /* comment is not closed before the end of the file");
            cursor = end + 2;
          }
        else
          break;
      }
  }

  std::string_view
  TextScanner::next_word()
  {
    skip_whitespace();
    const std::size_t begin = cursor;
    while (!at_end() && !is_blank(content[cursor]))
      ++cursor;
    return std::string_view(content).substr(begin, cursor - begin);
  }

  void
  TextScanner::expect_word(std::string_view   expected,
                           const std::string &context)
  {
    skip_whitespace();
    const std::size_t      begin = cursor;
    const std::string_view word  = next_word();
    if (word != expected)
      fail_at(begin,
              "expected '" + std::string(expected) + "' " + context +
                (word.empty() ? ", found the end of the file" :
                                ", found '" + std::string(word) + "'"));
  }

  std::int64_t
  TextScanner::read_integer(const std::string &context)
  {
    skip_whitespace();
    const std::size_t      begin = cursor;
    const std::string_view word  = next_word();
    if (word.empty())
      fail_at(begin, "the file ends early: expected " + context);
    std::int64_t value = 0;
    const auto [end, error] =
      std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc() || end != word.data() + word.size())
      fail_at(begin,
              "expected an integer (" + context + "), found '" +
                std::string(word) + "'");
    return value;
  }

  double
  TextScanner::read_double(const std::string &context)
  {
    skip_whitespace();
    const std::size_t      begin = cursor;
    const std::string_view word  = next_word();
    if (word.empty())
      fail_at(begin, "the file ends early: expected " + context);
    double value = 0;
    const auto [end, error] =
      std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc() || end != word.data() + word.size())
      fail_at(begin,
              "expected a number (" + context + "), found '" +
                std::string(word) + "'");
    return value;
  }

  const char *
  TextScanner::take_bytes(std::size_t n_bytes, const std::string &context)
  {
    require_bytes(n_bytes, context);
    const char *bytes = content.data() + cursor;
    cursor += n_bytes;
    return bytes;
  }

  void
  TextScanner::require_bytes(std::size_t        n_bytes,
                             const std::string &context) const
  {
    if (cursor > content.size() || content.size() - cursor < n_bytes)
      fail("the file ends early: " + std::to_string(n_bytes) +
           " bytes needed for " + context + ", " +
           std::to_string(content.size() - std::min(cursor, content.size())) +
           " left");
  }

  void
  TextScanner::require_room_for(std::int64_t       count,
                                std::size_t        min_bytes_each,
                                const std::string &what) const
  {
    const std::size_t left = content.size() - std::min(cursor, content.size());
    if (count > 0 && static_cast<std::uint64_t>(count) >
                       left / std::max<std::size_t>(min_bytes_each, 1))
      fail("the file ends early: it declares " + std::to_string(count) + " " +
           what + " but has only " + std::to_string(left) +
           " bytes left (truncated, or a wrong count)");
  }

  std::string
  TextScanner::where(std::size_t offset) const
  {
    offset = std::min(offset, content.size());
    if (binary_mode)
      return file_path + ", byte offset " + std::to_string(offset);
    const auto line =
      1 + std::count(content.begin(), content.begin() + offset, '\n');
    return file_path + ", line " + std::to_string(line);
  }

  void
  TextScanner::fail(const std::string &reason) const
  {
    fail_at(cursor, reason);
  }

  void
  TextScanner::fail_in_file(const std::string &reason) const
  {
    throw InputError(file_path + ": " + reason);
  }

  void
  TextScanner::fail_at(std::size_t offset, const std::string &reason) const
  {
    throw InputError(where(offset) + ": " + reason);
  }
} // namespace fsci::transfer::io::internal
