#ifndef FSCI_COUPLER_CHANNEL_CHANNEL_INTERNALS_HPP
#define FSCI_COUPLER_CHANNEL_CHANNEL_INTERNALS_HPP

// What both transports share: who the processes are and whether the partner
// is still alive, the text of a PartnerError, atomic file writes, polling.

#include "coupler/channel/channel.hpp"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fsci::coupler::internal
{
  using Clock = std::chrono::steady_clock;

  /** A process as its partner sees it: enough to tell whether it is alive. */
  struct ProcessIdentity
  {
    long        pid = 0;
    std::string host;
    /** Start time in clock ticks since boot (/proc/<pid>/stat): guards
     * against a pid reused by another process. */
    std::uint64_t start_ticks = 0;
    /** Random per Channel::open: tells this run's messages from others'. */
    std::uint64_t session = 0;
  };

  /** This process, with a fresh random session. */
  ProcessIdentity
  this_process();

  /**
   * True only if the process is known to be gone: on this host, it has
   * exited, is a zombie, or its pid now belongs to another process. A process
   * on another host is never known to be gone (only the timeouts apply).
   */
  bool
  is_gone(const ProcessIdentity &);

  /** "key value" lines; values run to the end of the line. */
  using KeyValues = std::map<std::string, std::string>;

  std::string
  format_identity(const ProcessIdentity &, const KeyValues &extra);
  /** Throws std::runtime_error if a key is missing or not a number. */
  ProcessIdentity
  parse_identity(const KeyValues &);

  std::string
  format_key_values(const KeyValues &);
  KeyValues
  parse_key_values(const std::string &text);

  /** The file's content, or false if it does not exist (yet). */
  bool
  read_file_if_present(const std::filesystem::path &,
                       std::vector<char> &content);
  bool
  read_file_if_present(const std::filesystem::path &, std::string &content);

  /** Writes "<path>.tmp<pid>" and renames it onto path (atomic). */
  void
  write_file_atomically(const std::filesystem::path &,
                        const char       *data,
                        const std::size_t size);

  /** A piece of a file to write: bytes in memory. */
  struct FilePiece
  {
    const char *data;
    std::size_t size;
  };

  /** The pieces one after the other, written and renamed as above. */
  void
  write_file_atomically(const std::filesystem::path &,
                        const std::vector<FilePiece> &pieces);

  /** Reads exactly size bytes from an open file (std::runtime_error). */
  void
  read_exactly(int                          file,
               char                        *data,
               std::size_t                  size,
               const std::filesystem::path &path);

  /** Now plus the given number of seconds. */
  inline Clock::time_point
  deadline_after(const double seconds)
  {
    return Clock::now() + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(seconds));
  }

  /**
   * The pause between two looks for something from the partner: a yield
   * only, for the first 20 ms after the start or the last progress (Open
   * MPI moves a message only while it is polled: with 2 ms instead, a
   * round trip of 1e6 doubles took 46 ms here rather than 17-23 ms), then
   * sleeps that grow from 0.1 ms to 5 ms, so that a long wait costs the
   * partner next to no CPU.
   */
  class Backoff
  {
  public:
    void
    pause();

    /** Something arrived: look again without sleeping for a while. */
    void
    reset();

  private:
    Clock::time_point         spin_until = Clock::now() + spin_time;
    std::chrono::microseconds sleep{100};

    static constexpr std::chrono::milliseconds spin_time{20};
  };

  /** Where a channel is, for the text of its PartnerErrors. */
  struct ChannelState
  {
    ChannelOptions options;
    std::int64_t   last_received_step      = 0;
    std::int32_t   last_received_iteration = 0;
    bool           received_any            = false;

    void
    note_received(const Message &);

    /**
     * "fluid: partner solid <what> while awaiting <awaited> (last message
     * received: step 3, iteration 2; timeout 300 s; <description>)".
     */
    std::string
    partner_error_text(const std::string &what,
                       const std::string &awaited,
                       const std::string &description) const;
  };

  /** Checks the options common to both transports (ChannelInputError). */
  void
  check_options(const ChannelOptions &);

  std::unique_ptr<Channel>
  open_file_channel(const ChannelOptions &, Role);
  std::unique_ptr<Channel>
  open_mpi_port_channel(const ChannelOptions &, Role);
} // namespace fsci::coupler::internal

#endif
