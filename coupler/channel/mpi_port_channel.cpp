// The mpi_ports transport: MPI_Open_port / MPI_Comm_accept on the accepting
// side, MPI_Comm_connect on the connecting side, both on MPI_COMM_SELF.
//
// MPI cannot cancel a blocked accept or connect, so neither is called before
// the partner is known to be there: the accepting side writes
// "<directory>/<name>.port" (port name, pid, host, session), the connecting
// side waits for it and answers with "<directory>/<name>.connecting" naming
// that session; only then do both enter MPI. Each wait is bounded by
// timeout_seconds and ends in a PartnerError. The short remaining window (the
// partner dies between its answer and the accept) is guarded by a watchdog
// thread that prints the reason and ends the process with
// partner_lost_exit_status.
//
// A message is several MPI messages (see message_codec.hpp): the size of its
// head (tag 1), the head (tag 2), then each array straight from and into the
// Message's own vectors (tag 3), in chunks of at most 1 MiB (each completed
// chunk tells the polling loop that the transfer progresses, see Backoff).
// send() returns once MPI has completed its requests: Open MPI moves data only
// inside MPI calls, so a message left in flight while its sender computes would
// not arrive. Small messages complete at once; a large one when the partner
// receives it, so the two sides must not both send large messages at the
// same time (in the Picard loop they take turns). Every wait polls
// MPI_Testsome against the deadline and, on this host, the partner's
// liveness.

#include "coupler/channel/channel.hpp"
#include "coupler/channel/channel_internals.hpp"
#include "coupler/channel/message_codec.hpp"

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <mpi.h>
#include <mutex>
#include <sstream>
#include <thread>
#include <type_traits>

namespace fsci::coupler::internal
{
  namespace
  {
    namespace fs = std::filesystem;

    constexpr int head_size_tag = 1;
    constexpr int head_tag      = 2;
    constexpr int data_tag      = 3;
    // A head holds names and texts only; more is a corrupt size.
    constexpr std::uint64_t max_head_bytes    = std::uint64_t(1) << 30;
    constexpr std::size_t   max_chunk_bytes   = std::size_t(1) << 20;
    constexpr auto          liveness_interval = std::chrono::milliseconds(100);

    std::string
    mpi_error_text(const int code)
    {
      char text[MPI_MAX_ERROR_STRING];
      int  length = 0;
      if (MPI_Error_string(code, text, &length) != MPI_SUCCESS)
        return "MPI error " + std::to_string(code);
      return std::string(text, length);
    }

    std::string
    format_seconds(const double value)
    {
      std::ostringstream text;
      text << value << " s";
      return text.str();
    }

    /**
     * Ends the process with a message if it is not destroyed before the
     * deadline: for MPI calls that would otherwise block forever.
     */
    class Watchdog
    {
    public:
      Watchdog(const Clock::time_point deadline, std::string message)
          : watcher([this, deadline, message = std::move(message)]() {
            std::unique_lock<std::mutex> lock(mutex);
            if (!stopped.wait_until(lock, deadline, [this]() { return done; }))
              {
                std::fprintf(stderr, "%s\n", message.c_str());
                std::fflush(stderr);
                std::_Exit(partner_lost_exit_status);
              }
          })
      {
      }

      ~Watchdog()
      {
        {
          std::lock_guard<std::mutex> lock(mutex);
          done = true;
        }
        stopped.notify_all();
        watcher.join();
      }

    private:
      std::mutex              mutex;
      std::condition_variable stopped;
      bool                    done = false;
      std::thread             watcher;
    };

    /** MPI_ERRORS_RETURN on MPI_COMM_SELF while it lives, then the old one. */
    class ReturnErrorsOnSelf
    {
    public:
      ReturnErrorsOnSelf()
      {
        MPI_Comm_get_errhandler(MPI_COMM_SELF, &previous);
        MPI_Comm_set_errhandler(MPI_COMM_SELF, MPI_ERRORS_RETURN);
      }

      ~ReturnErrorsOnSelf()
      {
        MPI_Comm_set_errhandler(MPI_COMM_SELF, previous);
        MPI_Errhandler_free(&previous);
      }

    private:
      MPI_Errhandler previous;
    };

    class MpiPortChannel : public Channel
    {
    public:
      MpiPortChannel(const ChannelOptions &options, const Role role)
          : self(this_process())
          , role(role)
      {
        state.options   = options;
        int initialized = 0;
        MPI_Initialized(&initialized);
        if (!initialized)
          throw ChannelInputError(
            "coupler: the mpi-ports channel of " + options.name +
            " needs MPI initialized by the program before Channel::open");
        std::error_code error;
        fs::create_directories(options.directory, error);
        if (error && !fs::is_directory(options.directory))
          throw ChannelInputError("coupler: cannot create channel directory " +
                                  options.directory + ": " + error.message());
        ReturnErrorsOnSelf errors_return;
        if (role == Role::accept)
          accept();
        else
          connect();
        MPI_Comm_set_errhandler(intercommunicator, MPI_ERRORS_RETURN);
      }

      ~MpiPortChannel() override
      {
        // Disconnecting from a lost partner could block.
        if (broken || is_gone(partner))
          return;
        // MPI_Comm_disconnect waits for the partner's; a partner that never
        // comes to it must not keep this process alive.
        Watchdog watchdog(deadline(),
                          state.partner_error_text(
                            "did not disconnect within " +
                              format_seconds(state.options.timeout_seconds),
                            "disconnect",
                            description()));
        MPI_Comm_disconnect(&intercommunicator);
      }

      void
      send(const Message &message) override
      {
        check_not_broken();
        const auto deadline = this->deadline();
        const auto taken    = "'" + message.kind + "' to be taken";
        outgoing_head =
          codec::encode_head(message, {self.session, ++sent_messages});
        outgoing_head_size = outgoing_head.size();
        std::vector<MPI_Request> requests;
        post(requests,
             MPI_Isend,
             &outgoing_head_size,
             sizeof(outgoing_head_size),
             head_size_tag,
             taken);
        post(requests,
             MPI_Isend,
             outgoing_head.data(),
             outgoing_head.size(),
             head_tag,
             taken);
        // The arrays go from the message's own memory, uncopied.
        for (const codec::Span &span : codec::data_spans(message))
          post(requests, MPI_Isend, span.data, span.bytes, data_tag, taken);
        wait_for(requests, deadline, taken, "took nothing for ");
      }

      Message
      receive() override
      {
        check_not_broken();
        const auto               deadline = this->deadline();
        std::vector<MPI_Request> requests;
        post(requests,
             MPI_Irecv,
             &incoming_head_size,
             sizeof(incoming_head_size),
             head_size_tag,
             awaited);
        wait_for(requests, deadline, awaited, "sent nothing for ");

        const auto        sequence = received_messages + 1;
        const std::string source   = "message " + std::to_string(sequence) +
                                   " from " + state.options.partner;
        if (incoming_head_size < codec::prefix_bytes ||
            incoming_head_size > max_head_bytes)
          fail("sent a message head of " + std::to_string(incoming_head_size) +
                 " bytes",
               awaited);
        incoming_head.assign(incoming_head_size, '\0');
        requests.clear();
        post(requests,
             MPI_Irecv,
             incoming_head.data(),
             incoming_head.size(),
             head_tag,
             awaited);
        wait_for(requests, deadline, awaited, "sent nothing for ");

        codec::Envelope envelope;
        Message message = codec::decode_head(incoming_head, envelope, source);
        if (envelope.session != partner.session ||
            envelope.sequence != sequence)
          fail("sent message " + std::to_string(envelope.sequence) +
                 " of session " + std::to_string(envelope.session) +
                 " where message " + std::to_string(sequence) + " of session " +
                 std::to_string(partner.session) + " was due",
               awaited);
        // Straight into the message's arrays. Should a cancel come too
        // late, the channel is broken and the message kept (incoming), so
        // that the memory outlives the requests.
        incoming = std::move(message);
        requests.clear();
        for (const codec::Span &span : codec::data_spans(incoming))
          post(requests, MPI_Irecv, span.data, span.bytes, data_tag, awaited);
        wait_for(requests, deadline, awaited, "sent nothing for ");
        ++received_messages;
        state.note_received(incoming);
        return std::move(incoming);
      }

      std::string
      description() const override
      {
        return "mpi-ports via " + state.options.directory + " (port " +
               port_name + "), " + state.options.name + " <-> " +
               state.options.partner + " (" +
               (role == Role::accept ? "accepting" : "connecting") + ")";
      }

    private:
      Clock::time_point
      deadline() const
      {
        return deadline_after(state.options.timeout_seconds);
      }

      fs::path
      port_path(const std::string &program) const
      {
        return fs::path(state.options.directory) / (program + ".port");
      }

      fs::path
      claim_path(const std::string &program) const
      {
        return fs::path(state.options.directory) / (program + ".connecting");
      }

      [[noreturn]] void
      fail(const std::string &what, const std::string &waiting_for)
      {
        broken = true;
        throw PartnerError(
          state.partner_error_text(what, waiting_for, description()));
      }

      void
      check(const int code, const std::string &waiting_for)
      {
        if (code != MPI_SUCCESS)
          fail("broke the connection (" + mpi_error_text(code) + ")",
               waiting_for);
      }

      void
      check_not_broken()
      {
        if (broken)
          throw PartnerError(state.partner_error_text("was lost earlier",
                                                      awaited,
                                                      description()));
      }

      // Posts MPI_Isend or MPI_Irecv of raw bytes, in chunks of at most
      // max_chunk_bytes (MPI counts are int; and each completed chunk tells
      // the polling that the transfer progresses).
      template <typename Operation, typename Bytes>
      void
      post(std::vector<MPI_Request> &requests,
           Operation                 operation,
           Bytes                    *data,
           const std::size_t         bytes,
           const int                 tag,
           const std::string        &waiting_for)
      {
        auto *begin = reinterpret_cast<
          std::conditional_t<std::is_const_v<Bytes>, const char, char> *>(data);
        std::size_t offset = 0;
        do
          {
            const auto chunk = std::min(max_chunk_bytes, bytes - offset);
            requests.emplace_back();
            check(operation(const_cast<char *>(begin + offset),
                            static_cast<int>(chunk),
                            MPI_BYTE,
                            0,
                            tag,
                            intercommunicator,
                            &requests.back()),
                  waiting_for);
            offset += chunk;
          }
        while (offset < bytes);
      }

      // Polls the requests to completion; completed ones become
      // MPI_REQUEST_NULL. Throws if the partner is known to be gone or the
      // deadline passes (then "<idle><timeout>" says what it did not do).
      void
      wait_for(std::vector<MPI_Request> &requests,
               const Clock::time_point   deadline,
               const std::string        &waiting_for,
               const std::string        &idle)
      {
        auto             next_liveness_check = Clock::now() + liveness_interval;
        std::vector<int> completed(requests.size());
        Backoff          backoff;
        while (true)
          {
            int count = 0;
            check(MPI_Testsome(static_cast<int>(requests.size()),
                               requests.data(),
                               &count,
                               completed.data(),
                               MPI_STATUSES_IGNORE),
                  waiting_for);
            if (count == MPI_UNDEFINED)
              return; // all complete
            if (count > 0)
              backoff.reset();

            std::string failure;
            const auto  now = Clock::now();
            if (now >= next_liveness_check)
              {
                next_liveness_check = now + liveness_interval;
                if (is_gone(partner))
                  failure = "(pid " + std::to_string(partner.pid) + " on " +
                            partner.host + ") has exited";
              }
            if (failure.empty() && now >= deadline)
              failure = idle + format_seconds(state.options.timeout_seconds);
            if (!failure.empty())
              {
                // The buffers are members, so they outlive the requests if
                // a cancel comes too late.
                for (auto &request : requests)
                  if (request != MPI_REQUEST_NULL)
                    {
                      MPI_Cancel(&request);
                      MPI_Request_free(&request);
                    }
                fail(failure, waiting_for);
              }
            backoff.pause();
          }
      }

      // Waits for a file that this run's partner wrote; `is_current` tells a
      // stale file of an earlier run from it.
      template <typename IsCurrent>
      KeyValues
      wait_for_file(const fs::path         &path,
                    const Clock::time_point deadline,
                    const IsCurrent        &is_current)
      {
        Backoff     backoff;
        std::string content;
        while (true)
          {
            if (read_file_if_present(path, content))
              {
                const auto values = parse_key_values(content);
                if (is_current(values))
                  return values;
              }
            if (Clock::now() >= deadline)
              throw PartnerError(state.partner_error_text(
                "did not come within " +
                  format_seconds(state.options.timeout_seconds),
                "connect",
                description()));
            backoff.pause();
          }
      }

      void
      accept()
      {
        const auto deadline                = this->deadline();
        char       port[MPI_MAX_PORT_NAME] = {};
        const int  opened                  = MPI_Open_port(MPI_INFO_NULL, port);
        if (opened != MPI_SUCCESS)
          throw PartnerError(state.partner_error_text(
            "cannot be waited for: MPI_Open_port failed (" +
              mpi_error_text(opened) + ")",
            "connect",
            description()));
        port_name = port;
        std::error_code ignored;
        fs::remove(claim_path(state.options.partner), ignored);
        const auto port_file = format_identity(self, {{"port", port_name}});
        write_file_atomically(port_path(state.options.name),
                              port_file.data(),
                              port_file.size());
        const std::string my_session = std::to_string(self.session);
        KeyValues         claim;
        try
          {
            claim = wait_for_file(claim_path(state.options.partner),
                                  deadline,
                                  [&my_session](const KeyValues &values) {
                                    const auto found =
                                      values.find("port_session");
                                    return found != values.end() &&
                                           found->second == my_session;
                                  });
          }
        catch (const PartnerError &)
          {
            fs::remove(port_path(state.options.name), ignored);
            MPI_Close_port(port);
            throw;
          }
        partner = parse_identity(claim);
        {
          Watchdog  watchdog(deadline,
                            state.partner_error_text(
                              "answered but did not connect within " +
                                format_seconds(state.options.timeout_seconds),
                              "connect",
                              description()));
          const int accepted = MPI_Comm_accept(
            port, MPI_INFO_NULL, 0, MPI_COMM_SELF, &intercommunicator);
          if (accepted != MPI_SUCCESS)
            throw PartnerError(
              state.partner_error_text("could not be accepted (" +
                                         mpi_error_text(accepted) + ")",
                                       "connect",
                                       description()));
        }
        MPI_Close_port(port);
        // The handshake files are of no use any more; a stale port file
        // would only make a later connecting side try a closed port.
        fs::remove(port_path(state.options.name), ignored);
        fs::remove(claim_path(state.options.partner), ignored);
      }

      void
      connect()
      {
        const auto deadline = this->deadline();
        const auto port_values =
          wait_for_file(port_path(state.options.partner),
                        deadline,
                        [](const KeyValues &values) {
                          // A port file whose writer has exited, or that
                          // this version cannot read, is of an earlier run.
                          try
                            {
                              return values.count("port") != 0 &&
                                     !is_gone(parse_identity(values));
                            }
                          catch (const std::runtime_error &)
                            {
                              return false;
                            }
                        });
        partner   = parse_identity(port_values);
        port_name = port_values.at("port");
        const auto claim =
          format_identity(self,
                          {{"port_session", std::to_string(partner.session)}});
        write_file_atomically(claim_path(state.options.name),
                              claim.data(),
                              claim.size());
        Watchdog  watchdog(deadline,
                          state.partner_error_text(
                            "did not accept within " +
                              format_seconds(state.options.timeout_seconds),
                            "connect",
                            description()));
        const int connected = MPI_Comm_connect(port_name.c_str(),
                                               MPI_INFO_NULL,
                                               0,
                                               MPI_COMM_SELF,
                                               &intercommunicator);
        if (connected != MPI_SUCCESS)
          throw PartnerError(
            state.partner_error_text("could not be reached at port " +
                                       port_name + " (" +
                                       mpi_error_text(connected) + ")",
                                     "connect",
                                     description()));
      }

      ChannelState      state;
      ProcessIdentity   self;
      ProcessIdentity   partner;
      Role              role;
      std::string       port_name;
      MPI_Comm          intercommunicator  = MPI_COMM_NULL;
      bool              broken             = false;
      std::uint64_t     sent_messages      = 0;
      std::uint64_t     received_messages  = 0;
      std::uint64_t     outgoing_head_size = 0;
      std::vector<char> outgoing_head;
      std::uint64_t     incoming_head_size = 0;
      std::vector<char> incoming_head;
      Message           incoming;
    };
  } // namespace

  std::unique_ptr<Channel>
  open_mpi_port_channel(const ChannelOptions &options, const Role role)
  {
    return std::make_unique<MpiPortChannel>(options, role);
  }
} // namespace fsci::coupler::internal
