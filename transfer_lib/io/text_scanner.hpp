// Internal to io/: a cursor over the whole content of a mesh file, for
// readers of formats that mix text and binary blocks (gmsh, OpenFOAM). Every
// error it raises is an InputError that names the file and the line (or, in
// a binary block, the byte offset) where reading stopped.
#pragma once

#include "transfer_lib/mesh/mesh.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace fsci::transfer::io::internal
{
  // The content of a file, decompressed when the name ends in ".gz". Throws
  // InputError if the file cannot be opened or decompressed.
  std::string
  read_file_content(const std::string &path);

  class TextScanner
  {
  public:
    TextScanner(std::string path, std::string content);

    const std::string &
    path() const
    {
      return file_path;
    }
    std::size_t
    position() const
    {
      return cursor;
    }
    void
    set_position(std::size_t position)
    {
      cursor = position;
    }
    bool
    at_end() const
    {
      return cursor >= content.size();
    }
    // The character at the cursor; '\0' at the end.
    char
    peek() const
    {
      return at_end() ? '\0' : content[cursor];
    }
    std::string_view
    text() const
    {
      return content;
    }

    // Skips blanks and line breaks; with `skip_comments`, also C and C++
    // comments (OpenFOAM files carry them in their banner).
    void
    skip_whitespace(bool skip_comments = false);
    // Skips blanks and returns the position of the next word, for messages
    // about that word.
    std::size_t
    start_of_next_word()
    {
      skip_whitespace();
      return cursor;
    }

    // The next run of non-blank characters; empty at the end of the file.
    std::string_view
    next_word();
    // Reads a word and throws unless it is `expected`.
    void
    expect_word(std::string_view expected, const std::string &context);

    std::int64_t
    read_integer(const std::string &context);
    double
    read_double(const std::string &context);

    // Binary reading: copies sizeof(T) bytes at the cursor in the host's byte
    // order (callers check the file's byte order first).
    template <typename T>
    T
    read_binary(const std::string &context)
    {
      require_bytes(sizeof(T), context);
      T value;
      std::memcpy(&value, content.data() + cursor, sizeof(T));
      cursor += sizeof(T);
      return value;
    }
    // A pointer to `n_bytes` bytes at the cursor, which it then passes.
    const char *
    take_bytes(std::size_t n_bytes, const std::string &context);
    // Throws the "file ends early" error unless `n_bytes` remain.
    void
    require_bytes(std::size_t n_bytes, const std::string &context) const;

    // Throws unless the rest of the file can hold `count` entries of at least
    // `min_bytes_each` bytes: a corrupt count must give an error, not an
    // allocation of gigabytes.
    void
    require_room_for(std::int64_t       count,
                     std::size_t        min_bytes_each,
                     const std::string &what) const;

    // "file, line N" for `offset` ("file, byte offset N" in binary mode).
    std::string
    where(std::size_t offset) const;
    // Throws InputError "<where>: <reason>" at the cursor or at `offset`.
    [[noreturn]] void
    fail(const std::string &reason) const;
    [[noreturn]] void
    fail_at(std::size_t offset, const std::string &reason) const;
    // Throws InputError "file: <reason>", for errors about the whole file or
    // an entry whose place in the file is not known any more.
    [[noreturn]] void
    fail_in_file(const std::string &reason) const;

    // Set while reading a binary block: line numbers mean nothing there, so
    // errors are located by byte offset.
    bool binary_mode = false;

  private:
    std::string file_path;
    std::string content;
    std::size_t cursor = 0;
  };
} // namespace fsci::transfer::io::internal
