#ifndef FSCI_COUPLER_CHANNEL_CHANNEL_HPP
#define FSCI_COUPLER_CHANNEL_CHANNEL_HPP

// The exchange between the coupled programs (fluid, solid): one ordered
// stream of messages each way, over files or over MPI ports. No OpenFOAM or
// deal.II type here; see coupler/README.md for the transports and timeouts.

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsci::coupler
{
  /** One message between the programs: a kind, where in the run, and data. */
  struct Message
  {
    /** A short word: "mesh", "ready", "state", "reaction", "end", "error", ...
     */
    std::string kind;
    /** Time step number (0 = handshake). */
    std::int64_t step = 0;
    /** Picard iteration within the step. */
    std::int32_t                                     iteration = 0;
    std::map<std::string, std::vector<double>>       reals;
    std::map<std::string, std::vector<std::int64_t>> integers;
    /** Small strings ("reason", names). */
    std::map<std::string, std::string> texts;
  };

  /** Same kind, step, iteration and arrays (doubles compared bit for bit). */
  bool
  operator==(const Message &, const Message &);
  bool
  operator!=(const Message &, const Message &);

  /**
   * The partner timed out, disconnected or died. what() names this program,
   * the partner, what was awaited (the message kind if known, or "connect"),
   * the step and iteration of the last message received, and the timeout.
   */
  class PartnerError : public std::runtime_error
  {
  public:
    using runtime_error::runtime_error;
  };

  /** Bad channel options (unknown transport, empty names, ...). */
  class ChannelInputError : public std::runtime_error
  {
  public:
    using runtime_error::runtime_error;
  };

  enum class Transport
  {
    files,
    mpi_ports
  };

  /** Who waits for whom at the start: the fluid accepts, the solid connects. */
  enum class Role
  {
    accept,
    connect
  };

  struct ChannelOptions
  {
    Transport transport = Transport::files;
    /**
     * files: the exchange directory (created if missing). mpi_ports: where
     * the accepting side writes the port name, "<directory>/<name>.port".
     */
    std::string directory;
    /** This program, e.g. "fluid". */
    std::string name;
    /** The other program, e.g. "solid". */
    std::string partner;
    /** Every wait on the partner: connect/accept and each receive. */
    double timeout_seconds = 300;
  };

  /** "files" | "mpi-ports"; anything else: ChannelInputError naming it. */
  Transport
  transport_from_string(const std::string &);
  /** The inverse of transport_from_string. */
  std::string to_string(Transport);

  class Channel
  {
  public:
    /**
     * Called by ONE process of each program (its rank 0). MPI, when used,
     * must already be initialized by the caller; accept/connect run on
     * MPI_COMM_SELF so the program's other ranks are not involved.
     * Throws ChannelInputError for bad options and PartnerError when the
     * partner does not come within timeout_seconds (mpi_ports: a blocked
     * MPI_Comm_accept/connect that passes the deadline terminates the
     * process instead, with the same message on stderr, since MPI offers
     * no way to cancel it).
     */
    static std::unique_ptr<Channel>
    open(const ChannelOptions &, Role);

    virtual ~Channel();

    virtual void
    send(const Message &) = 0;

    /**
     * The partner's next message (in order). Throws PartnerError after
     * timeout_seconds without one, or as soon as the partner is known to be
     * gone (its process has exited / the connection broke); never hangs.
     */
    virtual Message
    receive() = 0;

    /**
     * receive(), with expected_kind named as what was awaited in the text of
     * a PartnerError. The message that arrives may still be of another kind
     * (e.g. "error"): the caller checks.
     */
    Message
    receive(const std::string &expected_kind);

    /** One line for logs: transport, directory or port, partner. */
    virtual std::string
    description() const = 0;

  protected:
    /** What receive() waits for, as its PartnerError names it. */
    std::string awaited = "a message";
  };

  /**
   * The exit status of a process that the mpi_ports watchdog ended (a
   * blocked MPI_Comm_accept/connect past its deadline); programs that stop
   * on a PartnerError are meant to use it too.
   */
  constexpr int partner_lost_exit_status = 3;
} // namespace fsci::coupler

#endif
