#include "coupler/channel/channel.hpp"

#include "coupler/channel/channel_internals.hpp"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <random>
#include <signal.h>
#include <sstream>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

namespace fsci::coupler
{
  namespace
  {
    template <typename T>
    bool
    same_bits(const std::vector<T> &a, const std::vector<T> &b)
    {
      return a.size() == b.size() &&
             (a.empty() ||
              std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
    }

    template <typename T>
    bool
    same_arrays(const std::map<std::string, std::vector<T>> &a,
                const std::map<std::string, std::vector<T>> &b)
    {
      if (a.size() != b.size())
        return false;
      for (auto i = a.begin(), j = b.begin(); i != a.end(); ++i, ++j)
        if (i->first != j->first || !same_bits(i->second, j->second))
          return false;
      return true;
    }
  } // namespace

  bool
  operator==(const Message &a, const Message &b)
  {
    return a.kind == b.kind && a.step == b.step && a.iteration == b.iteration &&
           same_arrays(a.reals, b.reals) &&
           same_arrays(a.integers, b.integers) && a.texts == b.texts;
  }

  bool
  operator!=(const Message &a, const Message &b)
  {
    return !(a == b);
  }

  Transport
  transport_from_string(const std::string &name)
  {
    if (name == "files")
      return Transport::files;
    if (name == "mpi-ports")
      return Transport::mpi_ports;
    throw ChannelInputError("coupler: unknown channel transport '" + name +
                            "' (known: files, mpi-ports)");
  }

  std::string
  to_string(const Transport transport)
  {
    return transport == Transport::files ? "files" : "mpi-ports";
  }

  std::unique_ptr<Channel>
  Channel::open(const ChannelOptions &options, const Role role)
  {
    internal::check_options(options);
    if (options.transport == Transport::files)
      return internal::open_file_channel(options, role);
    return internal::open_mpi_port_channel(options, role);
  }

  Channel::~Channel() = default;

  Message
  Channel::receive(const std::string &expected_kind)
  {
    awaited = "'" + expected_kind + "'";
    try
      {
        Message message = receive();
        awaited         = "a message";
        return message;
      }
    catch (...)
      {
        awaited = "a message";
        throw;
      }
  }
} // namespace fsci::coupler

namespace fsci::coupler::internal
{
  namespace
  {
    std::string
    host_name()
    {
      char name[256] = {};
      if (gethostname(name, sizeof(name) - 1) != 0)
        return "unknown-host";
      return name;
    }

    // The fields of /proc/<pid>/stat after the command name, which is in
    // parentheses and may itself hold spaces and parentheses.
    bool
    read_process_status(const long pid, char &state, std::uint64_t &start)
    {
      std::ifstream file("/proc/" + std::to_string(pid) + "/stat");
      std::string   line;
      if (!std::getline(file, line))
        return false;
      const auto name_end = line.rfind(')');
      if (name_end == std::string::npos)
        return false;
      std::istringstream fields(line.substr(name_end + 1));
      fields >> state;
      // Fields 4 to 21 of proc(5), then starttime (field 22).
      std::string skipped;
      for (int field = 4; field <= 21; ++field)
        fields >> skipped;
      fields >> start;
      return static_cast<bool>(fields);
    }
  } // namespace

  ProcessIdentity
  this_process()
  {
    ProcessIdentity identity;
    identity.pid  = getpid();
    identity.host = host_name();
    char state    = '?';
    read_process_status(identity.pid, state, identity.start_ticks);
    std::random_device entropy;
    const auto         now =
      static_cast<std::uint64_t>(Clock::now().time_since_epoch().count());
    identity.session =
      ((static_cast<std::uint64_t>(entropy()) << 32) ^ entropy()) ^ now ^
      (static_cast<std::uint64_t>(identity.pid) << 40);
    return identity;
  }

  bool
  is_gone(const ProcessIdentity &process)
  {
    if (process.host != host_name() || process.pid <= 0)
      return false;
    char          state = '?';
    std::uint64_t start = 0;
    if (read_process_status(process.pid, state, start))
      return state == 'Z' || state == 'X' ||
             (process.start_ticks != 0 && start != process.start_ticks);
    // No /proc entry: on Linux the process is gone; elsewhere ask kill().
    return kill(static_cast<pid_t>(process.pid), 0) != 0 && errno == ESRCH;
  }

  std::string
  format_key_values(const KeyValues &values)
  {
    std::string text;
    for (const auto &[key, value] : values)
      text += key + " " + value + "\n";
    return text;
  }

  KeyValues
  parse_key_values(const std::string &text)
  {
    KeyValues          values;
    std::istringstream lines(text);
    std::string        line;
    while (std::getline(lines, line))
      {
        const auto space = line.find(' ');
        if (space != std::string::npos)
          values[line.substr(0, space)] = line.substr(space + 1);
      }
    return values;
  }

  std::string
  format_identity(const ProcessIdentity &process, const KeyValues &extra)
  {
    KeyValues values      = extra;
    values["pid"]         = std::to_string(process.pid);
    values["host"]        = process.host;
    values["start_ticks"] = std::to_string(process.start_ticks);
    values["session"]     = std::to_string(process.session);
    return format_key_values(values);
  }

  ProcessIdentity
  parse_identity(const KeyValues &values)
  {
    const auto value = [&values](const std::string &key) {
      const auto found = values.find(key);
      if (found == values.end())
        throw std::runtime_error("coupler: identity without '" + key + "'");
      return found->second;
    };
    const auto number = [&value](const std::string &key) {
      const std::string text = value(key);
      try
        {
          return std::stoull(text);
        }
      catch (const std::logic_error &)
        {
          throw std::runtime_error("coupler: identity with " + key + " '" +
                                   text + "'");
        }
    };
    ProcessIdentity process;
    process.pid         = static_cast<long>(number("pid"));
    process.host        = value("host");
    process.start_ticks = number("start_ticks");
    process.session     = number("session");
    return process;
  }

  bool
  read_file_if_present(const std::filesystem::path &path,
                       std::vector<char>           &content)
  {
    const int file = ::open(path.c_str(), O_RDONLY);
    if (file < 0)
      {
        if (errno == ENOENT)
          return false;
        throw std::runtime_error("coupler: cannot read " + path.string() +
                                 ": " + std::strerror(errno));
      }
    struct stat status;
    fstat(file, &status);
    content.resize(static_cast<std::size_t>(status.st_size));
    try
      {
        read_exactly(file, content.data(), content.size(), path);
      }
    catch (...)
      {
        ::close(file);
        throw;
      }
    ::close(file);
    return true;
  }

  bool
  read_file_if_present(const std::filesystem::path &path, std::string &content)
  {
    std::vector<char> bytes;
    if (!read_file_if_present(path, bytes))
      return false;
    content.assign(bytes.begin(), bytes.end());
    return true;
  }

  void
  write_file_atomically(const std::filesystem::path &path,
                        const char                  *data,
                        const std::size_t            size)
  {
    write_file_atomically(path, {{data, size}});
  }

  void
  write_file_atomically(const std::filesystem::path  &path,
                        const std::vector<FilePiece> &pieces)
  {
    const std::filesystem::path temporary =
      path.string() + ".tmp" + std::to_string(getpid());
    const int file =
      ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (file < 0)
      throw std::runtime_error("coupler: cannot write " + temporary.string() +
                               ": " + std::strerror(errno));
    for (const FilePiece &piece : pieces)
      {
        std::size_t written = 0;
        while (written < piece.size)
          {
            const auto n =
              ::write(file, piece.data + written, piece.size - written);
            if (n < 0 && errno == EINTR)
              continue;
            if (n < 0)
              {
                const std::string why = std::strerror(errno);
                ::close(file);
                throw std::runtime_error("coupler: cannot write " +
                                         temporary.string() + ": " + why);
              }
            written += static_cast<std::size_t>(n);
          }
      }
    ::close(file);
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error)
      throw std::runtime_error("coupler: cannot rename " + temporary.string() +
                               " to " + path.string() + ": " + error.message());
  }

  void
  read_exactly(const int                    file,
               char                        *data,
               const std::size_t            size,
               const std::filesystem::path &path)
  {
    std::size_t done = 0;
    while (done < size)
      {
        const auto n = ::read(file, data + done, size - done);
        if (n < 0 && errno == EINTR)
          continue;
        if (n <= 0)
          throw std::runtime_error(
            "coupler: cannot read " + path.string() + ": " +
            (n < 0 ? std::string(std::strerror(errno)) : "it ends early"));
        done += static_cast<std::size_t>(n);
      }
  }

  void
  Backoff::pause()
  {
    if (Clock::now() < spin_until)
      {
        std::this_thread::yield();
        return;
      }
    std::this_thread::sleep_for(sleep);
    sleep = std::min(sleep * 2, std::chrono::microseconds(5000));
  }

  void
  Backoff::reset()
  {
    spin_until = Clock::now() + spin_time;
    sleep      = std::chrono::microseconds(100);
  }

  void
  ChannelState::note_received(const Message &message)
  {
    last_received_step      = message.step;
    last_received_iteration = message.iteration;
    received_any            = true;
  }

  std::string
  ChannelState::partner_error_text(const std::string &what,
                                   const std::string &awaited,
                                   const std::string &description) const
  {
    std::ostringstream text;
    text << options.name << ": partner " << options.partner << " " << what
         << " while " << options.name << " awaited " << awaited << " (";
    if (received_any)
      text << "last message received: step " << last_received_step
           << ", iteration " << last_received_iteration;
    else
      text << "no message received yet";
    text << "; timeout " << options.timeout_seconds << " s; " << description
         << ")";
    return text.str();
  }

  void
  check_options(const ChannelOptions &options)
  {
    const auto is_plain_name = [](const std::string &name) {
      if (name.empty())
        return false;
      for (const char c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' ||
              c == '.' || c == '+'))
          return false;
      return true;
    };
    if (!is_plain_name(options.name))
      throw ChannelInputError(
        "coupler: channel name '" + options.name +
        "' must be a non-empty word of letters, digits, '_', '.', '+'");
    if (!is_plain_name(options.partner))
      throw ChannelInputError(
        "coupler: channel partner '" + options.partner +
        "' must be a non-empty word of letters, digits, '_', '.', '+'");
    if (options.partner == options.name)
      throw ChannelInputError("coupler: channel name and partner are both '" +
                              options.name + "'");
    if (options.directory.empty())
      throw ChannelInputError("coupler: channel directory is empty");
    if (!(options.timeout_seconds > 0))
      throw ChannelInputError("coupler: channel timeout_seconds must be > 0, "
                              "not " +
                              std::to_string(options.timeout_seconds));
  }
} // namespace fsci::coupler::internal
