// The files transport: every message is one file
// "<directory>/<from>-to-<to>.<8-digit sequence>.msg", renamed into place
// once complete, so a reader never sees half a message.
//
// Handshake and stale directories: each side writes "<name>.pid" (pid, host,
// process start time and a random session). The accepting side deletes the
// partner's pid file, waits for a fresh one (the connecting side rewrites it
// every 0.1 s while it waits), deletes the *.msg files of its pair left by
// an earlier run, and answers with its own pid file naming the partner's
// session as accepted. The connecting side sends nothing before it reads
// that answer, so no message of this run can be deleted, and every message
// header carries its sender's session, checked on receipt.

#include "coupler/channel/channel.hpp"
#include "coupler/channel/channel_internals.hpp"
#include "coupler/channel/message_codec.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <iomanip>
#include <sstream>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

namespace fsci::coupler::internal
{
  namespace
  {
    namespace fs = std::filesystem;

    // How often a waiting side looks at its partner's pid file or /proc
    // entry: often enough to notice a death well within a second.
    constexpr auto liveness_interval = std::chrono::milliseconds(100);

    class FileChannel : public Channel
    {
    public:
      FileChannel(const ChannelOptions &options, const Role role)
          : self(this_process())
          , role(role)
      {
        state.options = options;
        std::error_code error;
        fs::create_directories(directory(), error);
        if (error && !fs::is_directory(directory()))
          throw ChannelInputError("coupler: cannot create channel directory " +
                                  options.directory + ": " + error.message());
        if (role == Role::accept)
          accept();
        else
          connect();
      }

      void
      send(const Message &message) override
      {
        // Head, arrays and trailer straight from the message: no copy of
        // the arrays.
        const auto head =
          codec::encode_head(message, {self.session, ++sent_messages});
        std::vector<FilePiece> pieces = {{head.data(), head.size()}};
        for (const codec::Span &span : codec::data_spans(message))
          pieces.push_back({span.data, span.bytes});
        pieces.push_back({codec::trailer, sizeof(codec::trailer)});
        write_file_atomically(message_path(state.options.name,
                                           state.options.partner,
                                           sent_messages),
                              pieces);
      }

      Message
      receive() override
      {
        const auto sequence = received_messages + 1;
        const auto path =
          message_path(state.options.partner, state.options.name, sequence);
        const auto deadline = deadline_after(state.options.timeout_seconds);
        auto       next_liveness_check = Clock::now() + liveness_interval;
        Backoff    backoff;
        int        file;
        while ((file = ::open(path.c_str(), O_RDONLY)) < 0)
          {
            if (errno != ENOENT)
              throw std::runtime_error("coupler: cannot read " + path.string() +
                                       ": " + std::strerror(errno));
            const auto now = Clock::now();
            if (now >= next_liveness_check)
              {
                next_liveness_check = now + liveness_interval;
                if (is_gone(partner))
                  {
                    // Its last message may have landed just before it exited.
                    if ((file = ::open(path.c_str(), O_RDONLY)) >= 0)
                      break;
                    throw PartnerError(state.partner_error_text(
                      "(pid " + std::to_string(partner.pid) + " on " +
                        partner.host + ") has exited",
                      awaited,
                      description()));
                  }
              }
            if (now >= deadline)
              throw PartnerError(state.partner_error_text(
                "sent nothing for " +
                  format_seconds(state.options.timeout_seconds),
                awaited,
                description()));
            backoff.pause();
          }

        codec::Envelope envelope;
        Message         message;
        try
          {
            message = read_message(file, path, envelope);
          }
        catch (...)
          {
            ::close(file);
            throw;
          }
        ::close(file);
        if (envelope.session != partner.session ||
            envelope.sequence != sequence)
          throw PartnerError(state.partner_error_text(
            "left " + path.string() + " from another session (" +
              std::to_string(envelope.session) + ", expected " +
              std::to_string(partner.session) +
              "): does another run share the directory?",
            awaited,
            description()));
        ++received_messages;
        state.note_received(message);
        return message;
      }

      std::string
      description() const override
      {
        return "files in " + state.options.directory + ", " +
               state.options.name + " <-> " + state.options.partner + " (" +
               (role == Role::accept ? "accepting" : "connecting") + ")";
      }

    private:
      // The head, then the arrays read straight into the message's vectors.
      static Message
      read_message(const int        file,
                   const fs::path  &path,
                   codec::Envelope &envelope)
      {
        struct stat status;
        fstat(file, &status);
        const auto file_bytes = static_cast<std::uint64_t>(status.st_size);
        std::vector<char> head(codec::prefix_bytes);
        if (file_bytes < head.size())
          throw std::runtime_error("coupler: " + path.string() +
                                   " is not a coupler message: it ends early");
        read_exactly(file, head.data(), head.size(), path);
        const auto sizes = codec::decode_prefix(head.data(), path.string());
        if (sizes.description_bytes > file_bytes ||
            codec::prefix_bytes + sizes.description_bytes + sizes.data_bytes +
                sizeof(codec::trailer) !=
              file_bytes)
          throw std::runtime_error("coupler: " + path.string() +
                                   " is not a coupler message: its size does "
                                   "not match its prefix");
        head.resize(codec::prefix_bytes + sizes.description_bytes);
        read_exactly(file,
                     head.data() + codec::prefix_bytes,
                     sizes.description_bytes,
                     path);
        Message message = codec::decode_head(head, envelope, path.string());
        for (const codec::Span &span : codec::data_spans(message))
          read_exactly(file, span.data, span.bytes, path);
        char trailer[sizeof(codec::trailer)];
        read_exactly(file, trailer, sizeof(trailer), path);
        if (std::memcmp(trailer, codec::trailer, sizeof(trailer)) != 0)
          throw std::runtime_error("coupler: " + path.string() +
                                   " is not a coupler message: it does not "
                                   "end with its trailer");
        return message;
      }

      fs::path
      directory() const
      {
        return state.options.directory;
      }

      fs::path
      pid_path(const std::string &program) const
      {
        return directory() / (program + ".pid");
      }

      fs::path
      message_path(const std::string  &from,
                   const std::string  &to,
                   const std::uint64_t sequence) const
      {
        std::ostringstream name;
        name << from << "-to-" << to << "." << std::setw(8) << std::setfill('0')
             << sequence << ".msg";
        return directory() / name.str();
      }

      static std::string
      format_seconds(const double value)
      {
        std::ostringstream text;
        text << value << " s";
        return text.str();
      }

      void
      write_pid_file(const KeyValues &extra) const
      {
        const auto text = format_identity(self, extra);
        write_file_atomically(pid_path(state.options.name),
                              text.data(),
                              text.size());
      }

      [[noreturn]] void
      connect_timed_out() const
      {
        throw PartnerError(state.partner_error_text(
          "did not come within " +
            format_seconds(state.options.timeout_seconds),
          "connect",
          description()));
      }

      void
      accept()
      {
        const auto deadline = deadline_after(state.options.timeout_seconds);
        std::error_code ignored;
        fs::remove(pid_path(state.options.partner), ignored);
        // A stale pid file of our own must not answer the partner.
        fs::remove(pid_path(state.options.name), ignored);
        Backoff     backoff;
        std::string content;
        while (true)
          {
            if (read_file_if_present(pid_path(state.options.partner), content))
              {
                partner = parse_identity(parse_key_values(content));
                if (!is_gone(partner))
                  break;
                // Written after our deletion by a process that died since.
                fs::remove(pid_path(state.options.partner), ignored);
              }
            if (Clock::now() >= deadline)
              connect_timed_out();
            backoff.pause();
          }
        remove_messages_of_earlier_runs();
        write_pid_file({{"accepted", std::to_string(partner.session)}});
      }

      void
      remove_messages_of_earlier_runs() const
      {
        const std::string forward =
          state.options.name + "-to-" + state.options.partner + ".";
        const std::string backward =
          state.options.partner + "-to-" + state.options.name + ".";
        for (const auto &entry : fs::directory_iterator(directory()))
          {
            const std::string name = entry.path().filename().string();
            if (name.rfind(forward, 0) == 0 || name.rfind(backward, 0) == 0)
              {
                std::error_code ignored;
                fs::remove(entry.path(), ignored);
              }
          }
      }

      void
      connect()
      {
        const auto deadline = deadline_after(state.options.timeout_seconds);
        const std::string my_session        = std::to_string(self.session);
        auto              next_announcement = Clock::now();
        Backoff           backoff;
        std::string       content;
        while (true)
          {
            if (Clock::now() >= next_announcement)
              {
                // Again and again: the accepting side deletes it when it
                // opens, to be sure that the one it reads is of this run.
                write_pid_file({});
                next_announcement = Clock::now() + liveness_interval;
              }
            if (read_file_if_present(pid_path(state.options.partner), content))
              {
                const auto values   = parse_key_values(content);
                const auto accepted = values.find("accepted");
                if (accepted != values.end() && accepted->second == my_session)
                  {
                    partner = parse_identity(values);
                    return;
                  }
              }
            if (Clock::now() >= deadline)
              connect_timed_out();
            backoff.pause();
          }
      }

      ChannelState    state;
      ProcessIdentity self;
      ProcessIdentity partner;
      Role            role;
      std::uint64_t   sent_messages     = 0;
      std::uint64_t   received_messages = 0;
    };
  } // namespace

  std::unique_ptr<Channel>
  open_file_channel(const ChannelOptions &options, const Role role)
  {
    return std::make_unique<FileChannel>(options, role);
  }
} // namespace fsci::coupler::internal
