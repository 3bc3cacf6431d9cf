// The channel between two processes: coupler_channel_peer plays each side,
// as a plain process (files) or under an mpirun of its own (mpi-ports, with
// an ompi-server that each test starts and stops). The test reads what the
// peers did from their report files.

#include "coupler/channel/channel.hpp"
#include "coupler/channel/tests/exchange_messages.hpp"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iostream>
#include <map>
#include <optional>
#include <signal.h>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace fsci::coupler;
namespace fs = std::filesystem;
using Clock  = std::chrono::steady_clock;

namespace
{
  double
  seconds_since(const Clock::time_point start)
  {
    return std::chrono::duration<double>(Clock::now() - start).count();
  }

  bool
  contains(const std::string &text, const std::string &part)
  {
    return text.find(part) != std::string::npos;
  }

  std::string
  file_text(const fs::path &path)
  {
    std::ifstream      file(path);
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
  }

  class TemporaryDirectory
  {
  public:
    TemporaryDirectory()
    {
      std::string pattern =
        (fs::temp_directory_path() / "coupler-channel-XXXXXX").string();
      if (!mkdtemp(pattern.data()))
        throw std::runtime_error("mkdtemp failed");
      path = pattern;
    }

    ~TemporaryDirectory()
    {
      std::error_code ignored;
      fs::remove_all(path, ignored);
    }

    fs::path path;
  };

  /** A child process with its output in a log file. */
  class Process
  {
  public:
    Process(const std::vector<std::string> &command, const fs::path &log)
        : log(log)
    {
      pid = fork();
      if (pid == 0)
        {
          const auto output = std::freopen(log.c_str(), "w", stdout);
          if (output == nullptr || dup2(fileno(stdout), 2) < 0)
            _exit(127);
          // Open MPI refuses root without both.
          setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
          setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
          std::vector<char *> arguments;
          for (const auto &word : command)
            arguments.push_back(const_cast<char *>(word.c_str()));
          arguments.push_back(nullptr);
          execv(arguments[0], arguments.data());
          _exit(127);
        }
    }

    ~Process()
    {
      if (!status)
        {
          kill(pid, SIGKILL);
          waitpid(pid, nullptr, 0);
        }
    }

    /** The exit status, or nullopt (and the process killed) after limit. */
    std::optional<int>
    wait(const double limit_seconds)
    {
      const auto start = Clock::now();
      while (!status)
        {
          int        raw = 0;
          const auto got = waitpid(pid, &raw, WNOHANG);
          if (got == pid)
            status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
          else if (seconds_since(start) > limit_seconds)
            {
              kill(pid, SIGKILL);
              waitpid(pid, nullptr, 0);
              status = -1;
              return std::nullopt;
            }
          else
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
      return status;
    }

    std::string
    output() const
    {
      return file_text(log);
    }

    pid_t              pid;
    fs::path           log;
    std::optional<int> status;
  };

  /** The last value of each key of a peer's report. */
  std::map<std::string, std::string>
  read_report(const fs::path &path)
  {
    std::map<std::string, std::string> values;
    std::istringstream                 lines(file_text(path));
    std::string                        line;
    while (std::getline(lines, line))
      {
        const auto space = line.find(' ');
        if (space != std::string::npos)
          values[line.substr(0, space)] = line.substr(space + 1);
      }
    return values;
  }

  /** Waits until a line of the report starts with `line_start`. */
  bool
  wait_for_report(const fs::path    &path,
                  const std::string &line_start,
                  const double       limit_seconds)
  {
    const auto start = Clock::now();
    while (seconds_since(start) < limit_seconds)
      {
        std::istringstream lines(file_text(path));
        std::string        line;
        while (std::getline(lines, line))
          if (line.rfind(line_start, 0) == 0)
            return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    return false;
  }

  /** An ompi-server for the mpi-ports tests, stopped at the end. */
  class OmpiServer
  {
  public:
    explicit OmpiServer(const fs::path &directory)
        : uri_file(directory / "ompi-server.uri")
        , server({FSCI_COUPLER_OMPI_SERVER,
                  "--no-daemonize",
                  "--report-uri",
                  uri_file.string()},
                 directory / "ompi-server.log")
    {
      const auto start = Clock::now();
      while (file_text(uri_file).empty() && seconds_since(start) < 20)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      if (file_text(uri_file).empty())
        throw std::runtime_error("ompi-server did not start: " +
                                 server.output());
    }

    ~OmpiServer()
    {
      kill(server.pid, SIGTERM);
      server.wait(10);
    }

    fs::path uri_file;
    Process  server;
  };

  /** Starts peers for one transport in one exchange directory. */
  class PeerLauncher
  {
  public:
    PeerLauncher(const Transport transport, const fs::path &work)
        : transport(transport)
        , work(work)
        , exchange(work / "exchange")
    {
      if (transport == Transport::mpi_ports)
        server.emplace(work);
    }

    fs::path
    report(const std::string &name) const
    {
      return work / (name + ".report");
    }

    std::unique_ptr<Process>
    start(const std::string       &name,
          const std::string       &partner,
          const Role               role,
          const std::string       &scenario,
          const double             timeout_seconds,
          std::vector<std::string> extra = {}) const
    {
      std::vector<std::string> command;
      if (transport == Transport::mpi_ports)
        command = {FSCI_COUPLER_MPIRUN,
                   "-np",
                   "1",
                   "--ompi-server",
                   "file:" + server->uri_file.string()};
      std::ostringstream timeout;
      timeout << timeout_seconds;
      for (const std::string &word :
           {std::string(FSCI_COUPLER_CHANNEL_PEER),
            std::string("--transport"),
            to_string(transport),
            std::string("--directory"),
            exchange.string(),
            std::string("--name"),
            name,
            std::string("--partner"),
            partner,
            std::string("--role"),
            std::string(role == Role::accept ? "accept" : "connect"),
            std::string("--timeout"),
            timeout.str(),
            std::string("--scenario"),
            scenario,
            std::string("--report"),
            report(name).string()})
        command.push_back(word);
      command.insert(command.end(), extra.begin(), extra.end());
      return std::make_unique<Process>(command, work / (name + ".log"));
    }

    Transport                 transport;
    fs::path                  work;
    fs::path                  exchange;
    std::optional<OmpiServer> server;
  };

  // Every wait for a peer that should end is bounded by this: a hang fails
  // the test instead of stalling the suite.
  constexpr double hang_limit_seconds = 60;

  class ChannelBetweenProcesses : public ::testing::TestWithParam<Transport>
  {
  protected:
    TemporaryDirectory work;
  };

  std::string
  transport_name(const ::testing::TestParamInfo<Transport> &info)
  {
    return info.param == Transport::files ? "files" : "mpi_ports";
  }
} // namespace

TEST_P(ChannelBetweenProcesses, RoundTripCarriesEveryBitUnchanged)
{
  const PeerLauncher launcher(GetParam(), work.path);
  constexpr int      repeats = 5;
  auto               leader =
    launcher.start("fluid",
                   "solid",
                   Role::accept,
                   "exchange",
                   30,
                   {"--seed", "11", "--repeats", std::to_string(repeats)});
  auto echo = launcher.start("solid", "fluid", Role::connect, "exchange", 30);
  ASSERT_EQ(leader->wait(hang_limit_seconds), 0) << leader->output();
  ASSERT_EQ(echo->wait(hang_limit_seconds), 0) << echo->output();

  const auto leader_report = read_report(launcher.report("fluid"));
  const auto echo_report   = read_report(launcher.report("solid"));
  // The digest is computed here from the same seed: equal digests on both
  // transports mean the same bits on both.
  const std::string expected = test_support::exchange_digest(11, repeats);
  EXPECT_EQ(echo_report.at("received_digest"), expected);
  EXPECT_EQ(leader_report.at("sent_digest"), expected);
  EXPECT_EQ(leader_report.at("received_digest"), expected);
  EXPECT_EQ(leader_report.at("all_equal"), "1");
  std::cout << to_string(GetParam()) << ": round trip of 1e6 doubles "
            << leader_report.at("round_trip_1e6_doubles_fastest_s")
            << " s (fastest of " << repeats << "), "
            << leader_report.at("round_trip_1e6_doubles_mean_s")
            << " s (mean)\n";
}

TEST_P(ChannelBetweenProcesses, KilledPartnerIsReportedSoonNotAtTheTimeout)
{
  const PeerLauncher launcher(GetParam(), work.path);
  constexpr double   timeout = 30;
  auto               waiting =
    launcher.start("fluid", "solid", Role::accept, "receive", timeout);
  auto victim =
    launcher.start("solid", "fluid", Role::connect, "sleep", timeout);
  ASSERT_TRUE(wait_for_report(launcher.report("fluid"), "received state", 30))
    << waiting->output();
  ASSERT_TRUE(wait_for_report(launcher.report("solid"), "ready 1", 30));
  const pid_t victim_pid =
    std::stoi(read_report(launcher.report("solid")).at("pid"));

  const auto killed_at = Clock::now();
  ASSERT_EQ(kill(victim_pid, SIGKILL), 0);
  const bool   reported  = wait_for_report(launcher.report("fluid"),
                                        "partner_error ",
                                        hang_limit_seconds);
  const double detection = seconds_since(killed_at);
  ASSERT_TRUE(reported) << "the waiting side hung";
  const auto status = waiting->wait(hang_limit_seconds);
  ASSERT_TRUE(status.has_value()) << "the waiting side did not end";
  EXPECT_EQ(*status, partner_lost_exit_status) << waiting->output();
  // Well inside the 30 s timeout: the death itself was noticed (in about
  // 0.1 s; the bound is generous for a loaded machine).
  EXPECT_LT(detection, 10.0);
  const std::string error =
    read_report(launcher.report("fluid")).at("partner_error");
  EXPECT_TRUE(contains(error, "fluid: partner solid")) << error;
  EXPECT_TRUE(contains(error, "has exited")) << error;
  EXPECT_TRUE(contains(error, "awaited 'state'")) << error;
  EXPECT_TRUE(contains(error, "step 5, iteration 2")) << error;
  EXPECT_TRUE(contains(error, "timeout 30 s")) << error;
  victim->wait(hang_limit_seconds);
  std::cout << to_string(GetParam())
            << ": SIGKILL of the partner reported after " << detection
            << " s (timeout " << timeout << " s)\n";
}

TEST_P(ChannelBetweenProcesses, PartnerThatNeverComesTimesOutOnEitherSide)
{
  const PeerLauncher launcher(GetParam(), work.path);
  constexpr double   timeout = 2;
  // Two lonely peers at once, in the same directory but of different pairs.
  const auto start = Clock::now();
  auto       accepting =
    launcher.start("fluid", "solid", Role::accept, "open", timeout);
  auto connecting =
    launcher.start("heat", "structure", Role::connect, "open", timeout);
  for (auto *peer : {accepting.get(), connecting.get()})
    {
      const auto status = peer->wait(hang_limit_seconds);
      ASSERT_TRUE(status.has_value()) << "a lonely peer hung";
      EXPECT_EQ(*status, partner_lost_exit_status) << peer->output();
    }
  const double elapsed = seconds_since(start);
  for (const auto &[name, partner] :
       {std::pair<std::string, std::string>{"fluid", "solid"},
        std::pair<std::string, std::string>{"heat", "structure"}})
    {
      const std::string error =
        read_report(launcher.report(name)).at("partner_error");
      EXPECT_TRUE(contains(error, name + ": partner " + partner)) << error;
      EXPECT_TRUE(contains(error, "did not come within 2 s")) << error;
      EXPECT_TRUE(contains(error, "awaited connect")) << error;
      EXPECT_TRUE(contains(error, "no message received yet")) << error;
    }
  std::cout << to_string(GetParam()) << ": both lonely peers ended after "
            << elapsed << " s (timeout " << timeout << " s)\n";
}

TEST_P(ChannelBetweenProcesses,
       HandshakeFilesOfAnEarlierRunAreNotTakenForThisRun)
{
  const PeerLauncher launcher(GetParam(), work.path);
  // An earlier run that ended: its messages (files) and pid files stay.
  {
    auto leader = launcher.start(
      "fluid", "solid", Role::accept, "exchange", 30, {"--seed", "1"});
    auto echo = launcher.start("solid", "fluid", Role::connect, "exchange", 30);
    ASSERT_EQ(leader->wait(hang_limit_seconds), 0) << leader->output();
    ASSERT_EQ(echo->wait(hang_limit_seconds), 0) << echo->output();
  }
  if (GetParam() == Transport::mpi_ports)
    {
      // A port file left by an accepting side that died (kill -9 leaves it):
      // a reaped child's pid is a process that is gone.
      const pid_t dead = fork();
      if (dead == 0)
        _exit(0);
      waitpid(dead, nullptr, 0);
      std::ofstream(launcher.exchange / "fluid.port") << "host " << [] {
        char name[256] = {};
        gethostname(name, sizeof(name) - 1);
        return std::string(name);
      }() << "\npid " << dead << "\nport 1.0:1\nsession 7\nstart_ticks 0\n";
    }
  fs::remove(launcher.report("fluid"));
  fs::remove(launcher.report("solid"));

  // This run: the connecting side comes first and finds only stale files.
  auto echo = launcher.start("solid", "fluid", Role::connect, "exchange", 30);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  auto leader = launcher.start(
    "fluid", "solid", Role::accept, "exchange", 30, {"--seed", "2"});
  ASSERT_EQ(leader->wait(hang_limit_seconds), 0) << leader->output();
  ASSERT_EQ(echo->wait(hang_limit_seconds), 0) << echo->output();
  EXPECT_EQ(read_report(launcher.report("solid")).at("received_digest"),
            test_support::exchange_digest(2, 1));
  EXPECT_EQ(read_report(launcher.report("fluid")).at("all_equal"), "1");
  if (GetParam() == Transport::files)
    // The messages of this run are kept, and only those.
    EXPECT_TRUE(fs::exists(launcher.exchange / "fluid-to-solid.00000005.msg"));
}

INSTANTIATE_TEST_SUITE_P(Transports,
                         ChannelBetweenProcesses,
                         ::testing::Values(Transport::files,
                                           Transport::mpi_ports),
                         transport_name);

TEST(MpiPortsChannel, ConnectToAPortThatIsNeverAcceptedEndsTheProcess)
{
  TemporaryDirectory work;
  const PeerLauncher launcher(Transport::mpi_ports, work.path);
  auto               silent =
    launcher.start("fluid", "solid", Role::accept, "port-no-accept", 30);
  ASSERT_TRUE(wait_for_report(launcher.report("fluid"), "ready ", 30))
    << file_text(launcher.report("fluid")) << silent->output();
  auto connecting =
    launcher.start("solid", "fluid", Role::connect, "receive", 2);
  const auto status = connecting->wait(hang_limit_seconds);
  ASSERT_TRUE(status.has_value()) << "MPI_Comm_connect hung";
  // The watchdog ended it: no report line after "pid", the reason on stderr.
  EXPECT_NE(*status, 0);
  const std::string output = connecting->output();
  EXPECT_TRUE(
    contains(output, "solid: partner fluid did not accept within 2 s"))
    << output;
  EXPECT_EQ(read_report(launcher.report("solid")).count("exit"), 0u);
  kill(std::stoi(read_report(launcher.report("fluid")).at("pid")), SIGKILL);
  silent->wait(hang_limit_seconds);
}

TEST(FilesChannel, ReceiveTimesOutNamingWhatItAwaited)
{
  TemporaryDirectory work;
  ChannelOptions     fluid_options;
  fluid_options.directory       = (work.path / "exchange").string();
  fluid_options.name            = "fluid";
  fluid_options.partner         = "solid";
  fluid_options.timeout_seconds = 0.5;
  ChannelOptions solid_options  = fluid_options;
  solid_options.name            = "solid";
  solid_options.partner         = "fluid";

  std::unique_ptr<Channel> fluid;
  std::thread              accepting(
    [&] { fluid = Channel::open(fluid_options, Role::accept); });
  auto solid = Channel::open(solid_options, Role::connect);
  accepting.join();

  Message state;
  state.kind       = "state";
  state.step       = 3;
  state.iteration  = 1;
  state.reals["u"] = {1.0, 2.0};
  solid->send(state);
  EXPECT_EQ(fluid->receive(), state);
  try
    {
      fluid->receive("state");
      FAIL() << "received a message nobody sent";
    }
  catch (const PartnerError &error)
    {
      const std::string text = error.what();
      EXPECT_TRUE(contains(text, "fluid: partner solid sent nothing for 0.5 s"))
        << text;
      EXPECT_TRUE(contains(text, "awaited 'state'")) << text;
      EXPECT_TRUE(contains(text, "last message received: step 3, iteration 1"))
        << text;
      EXPECT_TRUE(contains(text, fluid_options.directory)) << text;
    }
  EXPECT_TRUE(
    fs::exists(work.path / "exchange" / "solid-to-fluid.00000001.msg"));
}

TEST(ChannelOptions, BadOptionsAreChannelInputErrors)
{
  EXPECT_EQ(transport_from_string("files"), Transport::files);
  EXPECT_EQ(transport_from_string("mpi-ports"), Transport::mpi_ports);
  try
    {
      transport_from_string("mpi_ports");
      FAIL();
    }
  catch (const ChannelInputError &error)
    {
      EXPECT_TRUE(contains(error.what(), "'mpi_ports'")) << error.what();
    }

  TemporaryDirectory work;
  ChannelOptions     options;
  options.directory = work.path.string();
  options.name      = "fluid";
  options.partner   = "solid";
  auto bad          = options;
  bad.name          = "";
  EXPECT_THROW(Channel::open(bad, Role::accept), ChannelInputError);
  bad         = options;
  bad.partner = "fluid";
  EXPECT_THROW(Channel::open(bad, Role::accept), ChannelInputError);
  bad                 = options;
  bad.timeout_seconds = 0;
  EXPECT_THROW(Channel::open(bad, Role::accept), ChannelInputError);
  // This test process never initialized MPI.
  bad           = options;
  bad.transport = Transport::mpi_ports;
  try
    {
      Channel::open(bad, Role::accept);
      FAIL();
    }
  catch (const ChannelInputError &error)
    {
      EXPECT_TRUE(contains(error.what(), "needs MPI initialized"))
        << error.what();
    }
}
