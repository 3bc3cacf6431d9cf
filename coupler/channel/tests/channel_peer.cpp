// coupler_channel_peer: one side of a channel, for the channel tests, which
// start two of these as separate processes (under two mpiruns for
// mpi-ports). What it did goes to the --report file, one "key value" line
// at a time, flushed at once so that the test can follow it.
//
//   coupler_channel_peer --transport files|mpi-ports --directory D
//     --name N --partner P --role accept|connect --timeout SECONDS
//     --scenario SCENARIO --report FILE [--seed N] [--repeats N]
//
// Scenarios:
//   exchange         accept side: sends the test messages (seeded), receives
//                    each one echoed, checks it bit for bit, reports digests
//                    and the round-trip time of 1e6 doubles; connect side:
//                    echoes until "end".
//   receive          opens, reports "ready", receives until "end".
//   sleep            opens, sends a "state" of step 5, iteration 2, reports
//                    "ready" and sleeps (the test kills it).
//   open             opens (the test gives it no partner).
//   port-no-accept   mpi-ports accept side that opens a port and announces
//                    it but never accepts (the connecting side must not
//                    hang).
// Exit status: 0 done, partner_lost_exit_status on a PartnerError (reported
// as "partner_error <what>"), 1 for anything else.

#include "coupler/channel/channel.hpp"
#include "coupler/channel/channel_internals.hpp"
#include "coupler/channel/tests/exchange_messages.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <mpi.h>
#include <random>
#include <sstream>
#include <thread>
#include <unistd.h>

using namespace fsci::coupler;
using fsci::coupler::test_support::Digest;
using fsci::coupler::test_support::test_messages;

namespace
{
  std::ofstream report;

  void
  say(const std::string &key, const std::string &value)
  {
    report << key << " " << value << std::endl;
  }

  void
  exchange_as_leader(Channel &channel, const unsigned seed, const int repeats)
  {
    Digest sent_digest, received_digest;
    bool   all_equal = true;
    double fastest   = std::numeric_limits<double>::infinity();
    double total     = 0;
    int    timed     = 0;
    for (const Message &message : test_messages(seed))
      {
        const bool is_large = message.kind == test_support::repeated_kind;
        for (int repeat = 0; repeat < (is_large ? repeats : 1); ++repeat)
          {
            const auto start = std::chrono::steady_clock::now();
            channel.send(message);
            const Message echo = channel.receive(message.kind);
            const std::chrono::duration<double> seconds =
              std::chrono::steady_clock::now() - start;
            if (is_large)
              {
                fastest = std::min(fastest, seconds.count());
                total += seconds.count();
                ++timed;
              }
            sent_digest.add(message);
            received_digest.add(echo);
            all_equal = all_equal && echo == message;
          }
      }
    Message end;
    end.kind = "end";
    channel.send(end);
    say("sent_digest", sent_digest.hex());
    say("received_digest", received_digest.hex());
    say("all_equal", all_equal ? "1" : "0");
    say("round_trip_1e6_doubles_fastest_s", std::to_string(fastest));
    say("round_trip_1e6_doubles_mean_s", std::to_string(total / timed));
  }

  void
  exchange_as_echo(Channel &channel)
  {
    Digest received_digest;
    while (true)
      {
        const Message message = channel.receive();
        if (message.kind == "end")
          break;
        received_digest.add(message);
        channel.send(message);
      }
    say("received_digest", received_digest.hex());
  }

  // An accept side that announces a real port in the channel's own port
  // file format and then never accepts.
  void
  announce_port_without_accepting(const ChannelOptions &options)
  {
    char port[MPI_MAX_PORT_NAME] = {};
    MPI_Open_port(MPI_INFO_NULL, port);
    std::filesystem::create_directories(options.directory);
    const auto text =
      internal::format_identity(internal::this_process(), {{"port", port}});
    internal::write_file_atomically(std::filesystem::path(options.directory) /
                                      (options.name + ".port"),
                                    text.data(),
                                    text.size());
    say("ready", port);
    std::this_thread::sleep_for(std::chrono::hours(1));
  }
} // namespace

int
main(int argc, char **argv)
{
  std::map<std::string, std::string> arguments;
  for (int i = 1; i + 1 < argc; i += 2)
    arguments[argv[i]] = argv[i + 1];
  const auto argument = [&arguments](const std::string &key,
                                     const std::string &fallback = "") {
    const auto found = arguments.find("--" + key);
    if (found != arguments.end())
      return found->second;
    if (fallback.empty())
      {
        std::cerr << "coupler_channel_peer: --" << key << " is missing\n";
        std::exit(1);
      }
    return fallback;
  };

  report.open(argument("report"), std::ios::app);
  say("pid", std::to_string(getpid()));

  ChannelOptions options;
  options.transport       = transport_from_string(argument("transport"));
  options.directory       = argument("directory");
  options.name            = argument("name");
  options.partner         = argument("partner");
  options.timeout_seconds = std::stod(argument("timeout", "30"));
  const Role role = argument("role") == "accept" ? Role::accept : Role::connect;
  const std::string scenario = argument("scenario");

  // The files transport needs no MPI; mpi-ports needs the program to have
  // initialized it, as the fluid and the solid do.
  const bool uses_mpi = options.transport == Transport::mpi_ports;
  if (uses_mpi)
    MPI_Init(&argc, &argv);
  int status = 0;
  try
    {
      if (scenario == "port-no-accept")
        announce_port_without_accepting(options);
      auto channel = Channel::open(options, role);
      say("opened", channel->description());
      if (scenario == "exchange" && role == Role::accept)
        exchange_as_leader(*channel,
                           std::stoul(argument("seed", "1")),
                           std::stoi(argument("repeats", "1")));
      else if (scenario == "exchange")
        exchange_as_echo(*channel);
      else if (scenario == "receive")
        {
          say("ready", "1");
          while (true)
            {
              const Message message = channel->receive("state");
              say("received", message.kind);
              if (message.kind == "end")
                break;
            }
        }
      else if (scenario == "sleep")
        {
          Message state;
          state.kind      = "state";
          state.step      = 5;
          state.iteration = 2;
          channel->send(state);
          say("ready", "1");
          std::this_thread::sleep_for(std::chrono::hours(1));
        }
      else if (scenario != "open")
        throw std::runtime_error("unknown scenario " + scenario);
    }
  catch (const PartnerError &error)
    {
      say("partner_error", error.what());
      status = partner_lost_exit_status;
    }
  catch (const std::exception &error)
    {
      say("error", error.what());
      status = 1;
    }
  say("exit", std::to_string(status));
  if (uses_mpi && status == 0)
    MPI_Finalize();
  return status;
}
