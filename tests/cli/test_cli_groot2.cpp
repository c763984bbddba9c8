// `servotree run TREE --groot2 PORT`, end to end: the real command ticks an engine-only tree
// while a ZeroMQ client asks it, as Groot2 does, for the tree, the node statuses and the root
// blackboard; the replies are checked against the protocol's layout (docs/groot2.md). Also the
// errors of --groot2: a port that is taken, a port out of range.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "groot2_test_client.hpp"

using namespace servotree::cli_tests;
using servotree::groot2_tests::Groot2Client;
using servotree::groot2_tests::header;
using servotree::groot2_tests::statusesOf;

namespace {

// Runs until killed: a tree that finishes by itself could end before the client is served.
// The main tree's ID is what tells this run's replies from those of any other publisher.
constexpr const char* kWatchedTree = R"(<root BTCPP_format="4" main_tree_to_execute="CliGroot2Watched">
  <BehaviorTree ID="CliGroot2Watched">
    <Sequence name="job">
      <Script name="init" code="cycles_done := 0"/>
      <Repeat name="cycles" num_cycles="-1">
        <Sequence name="cycle">
          <Sleep name="wait" msec="20"/>
          <Script name="count" code="cycles_done += 1"/>
        </Sequence>
      </Repeat>
    </Sequence>
  </BehaviorTree>
</root>
)";

std::filesystem::path tempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("servotree_cli_groot2_" + std::to_string(::getpid()) + "_" + name);
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A TCP port the kernel had free for PORT and PORT+1 a moment ago (someone may take it before
/// servotree binds it; the caller then tries another).
unsigned freePortPair() {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int probe = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_ANY);
    socklen_t length = sizeof(address);
    if (::bind(probe, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0 ||
        ::getsockname(probe, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
      ::close(probe);
      continue;
    }
    const unsigned port = ntohs(address.sin_port);
    const int next = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in next_address = address;
    next_address.sin_port = htons(static_cast<std::uint16_t>(port + 1));
    const bool pair_free = port < 65534 && ::bind(next, reinterpret_cast<sockaddr*>(&next_address), sizeof(next_address)) == 0;
    ::close(next);
    ::close(probe);
    if (pair_free) return port;
  }
  throw std::runtime_error("no free pair of TCP ports");
}

/// `servotree ARGS` running in the background, its stdout and stderr going to files. Killed
/// (SIGTERM) when destroyed, and by the kernel if this test process dies first.
class BackgroundServotree {
 public:
  explicit BackgroundServotree(const std::vector<std::string>& args)
      : out_(tempPath("run.out")), err_(tempPath("run.err")) {
    std::vector<std::string> argv_text{SERVOTREE_EXE};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& arg : argv_text) argv.push_back(arg.data());
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      const int out = ::open(out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = ::open(err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(out, STDOUT_FILENO);
      ::dup2(err, STDERR_FILENO);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  ~BackgroundServotree() {
    stop();
    std::filesystem::remove(out_);
    std::filesystem::remove(err_);
  }
  BackgroundServotree(const BackgroundServotree&) = delete;
  BackgroundServotree& operator=(const BackgroundServotree&) = delete;

  /// The wait status if the process has ended (without waiting for it), else nothing.
  std::optional<int> exited() {
    if (wait_status_) return wait_status_;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) wait_status_ = status;
    return wait_status_;
  }
  /// Sends SIGTERM if it still runs and waits for it; returns the wait status.
  int stop() {
    if (!exited()) {
      ::kill(pid_, SIGTERM);
      int status = 0;
      ::waitpid(pid_, &status, 0);
      wait_status_ = status;
    }
    return *wait_status_;
  }
  std::string err() const { return readFile(err_); }

 private:
  std::filesystem::path out_, err_;
  pid_t pid_ = -1;
  std::optional<int> wait_status_;
};

/// The status bytes the protocol defines: 0-4 (IDLE..SKIPPED), 10 + 1..4 (back to IDLE from that).
bool isProtocolStatus(int status) { return (status >= 0 && status <= 4) || (status >= 11 && status <= 14); }

constexpr int kRunning = 1, kSuccess = 2, kIdleAfterSuccess = 12;

class CliGroot2 : public ::testing::Test {
 protected:
  void SetUp() override {
    tree_file_ = tempPath("watched.xml");
    std::ofstream(tree_file_) << kWatchedTree;
  }
  void TearDown() override { std::filesystem::remove(tree_file_); }

  /// Starts `servotree run TREE --groot2 PORT` on a free port and returns the full-tree reply
  /// once this run answers. A port taken between the probe and servotree's bind makes servotree
  /// exit 2 naming it; then another port is tried.
  std::vector<std::string> startAndRequestTree() {
    for (int attempt = 0; attempt < 10; ++attempt) {
      client_.reset();
      run_.reset();  // before the next run opens the same output files
      port_ = freePortPair();
      run_ = std::make_unique<BackgroundServotree>(
          std::vector<std::string>{"run", tree_file_.string(), "--groot2", std::to_string(port_)});
      client_ = std::make_unique<Groot2Client>(port_);
      // Polled in short waits so that a run that ended is noticed; the bound only keeps a
      // broken publisher from hanging the test.
      for (int poll = 0; poll < 300; ++poll) {
        auto reply = client_->request({header('T', 100 + std::uint32_t(poll))}, 200);
        if (reply.size() == 2 && reply[1].find("CliGroot2Watched") != std::string::npos) return reply;
        if (auto status = run_->exited()) {
          const std::string err = run_->err();
          if (err.find("cannot listen on TCP port") == std::string::npos)
            throw std::runtime_error("servotree run --groot2 ended (wait status " + std::to_string(*status) +
                                     ") before answering: " + err);
          break;  // the port was taken: try another
        }
      }
      if (!run_->exited()) throw std::runtime_error("servotree run --groot2 " + std::to_string(port_) + " never answered");
    }
    throw std::runtime_error("no port servotree could listen on");
  }

  /// A status request's reply; the layout (header, 3 bytes per node) is checked on each.
  std::map<std::uint16_t, std::uint8_t> requestStatuses(std::size_t node_count) {
    const std::uint32_t id = ++request_id_;
    const auto reply = client_->request({header('S', id)});
    if (reply.size() != 2) throw std::runtime_error("no two-part reply to a status request");
    EXPECT_EQ(reply[0].size(), 22u);
    EXPECT_EQ(reply[0].substr(0, 6), header('S', id));
    EXPECT_EQ(reply[1].size(), 3 * node_count);
    return statusesOf(reply[1]);
  }

  std::filesystem::path tree_file_;
  unsigned port_ = 0;
  std::unique_ptr<BackgroundServotree> run_;
  std::unique_ptr<Groot2Client> client_;
  std::uint32_t request_id_ = 1000;
};

TEST_F(CliGroot2, RunServesTheTreeAndTheStatusesOfItsTicksToAGroot2Client) {
  const std::vector<std::string> tree_reply = startAndRequestTree();
  // Reply header: the request's 6 bytes echoed, then the 16-byte id of this run's tree.
  ASSERT_EQ(tree_reply[0].size(), 22u);
  EXPECT_EQ(tree_reply[0][0], char(2));
  EXPECT_EQ(tree_reply[0][1], 'T');
  const std::string tree_uuid = tree_reply[0].substr(6);

  // The full tree: the main tree as instantiated, each node with its name and uid.
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(tree_reply[1].c_str()), tinyxml2::XML_SUCCESS) << tree_reply[1];
  const tinyxml2::XMLElement* main_tree = doc.RootElement()->FirstChildElement("BehaviorTree");
  ASSERT_NE(main_tree, nullptr) << tree_reply[1];
  EXPECT_STREQ(main_tree->Attribute("ID"), "CliGroot2Watched");
  std::map<std::string, int> uid_of;
  std::vector<const tinyxml2::XMLElement*> pending{main_tree->FirstChildElement()};
  while (!pending.empty()) {
    const tinyxml2::XMLElement* element = pending.back();
    pending.pop_back();
    ASSERT_NE(element->Attribute("name"), nullptr) << element->Name();
    uid_of[element->Attribute("name")] = element->IntAttribute("_uid", -1);
    for (auto* child = element->FirstChildElement(); child; child = child->NextSiblingElement()) pending.push_back(child);
  }
  const std::map<std::string, int> expected_uids{{"job", 1}, {"init", 2}, {"cycles", 3}, {"cycle", 4}, {"wait", 5}, {"count", 6}};
  EXPECT_EQ(uid_of, expected_uids);
  EXPECT_STREQ(main_tree->FirstChildElement("Sequence")->FirstChildElement("Repeat")->Attribute("num_cycles"), "-1");
  EXPECT_NE(tree_reply[1].find("<TreeNodesModel>"), std::string::npos);
  EXPECT_NE(tree_reply[1].find("<Action ID=\"Sleep\">"), std::string::npos);

  // Statuses: every node of the tree reply, once, with a status the protocol defines. They
  // follow the ticks: the first cycle's `count` goes from never run (IDLE) to back-to-IDLE
  // after a SUCCESS (12) once its cycle is over, which only ticking can do.
  std::map<std::uint16_t, std::uint8_t> statuses;
  bool cycle_finished = false;
  for (int poll = 0; poll < 3000 && !cycle_finished; ++poll) {
    statuses = requestStatuses(uid_of.size());
    std::set<int> uids;
    for (const auto& [uid, status] : statuses) {
      uids.insert(uid);
      EXPECT_TRUE(isProtocolStatus(status)) << "uid " << uid << ": status byte " << int(status);
    }
    ASSERT_EQ(uids, (std::set<int>{1, 2, 3, 4, 5, 6}));
    cycle_finished = statuses.at(uid_of.at("count")) == kIdleAfterSuccess;
    if (!cycle_finished) ::usleep(10000);  // let the tree tick; the bound only guards against a hang
  }
  ASSERT_TRUE(cycle_finished) << "the tree's first cycle never showed as finished";
  // The run goes on: the root and the loop stay RUNNING; `init` keeps its SUCCESS until the
  // root Sequence ends (which it never does).
  EXPECT_EQ(statuses.at(uid_of.at("job")), kRunning);
  EXPECT_EQ(statuses.at(uid_of.at("cycles")), kRunning);
  EXPECT_EQ(statuses.at(uid_of.at("init")), kSuccess);

  // The root blackboard, asked for by the main tree's ID: MessagePack naming the entry the
  // scripts write.
  const auto blackboard = client_->request({header('B', 7), "CliGroot2Watched"});
  ASSERT_EQ(blackboard.size(), 2u);
  EXPECT_EQ(blackboard[0].substr(0, 6), header('B', 7));
  EXPECT_EQ(blackboard[0].substr(6), tree_uuid);  // the same run's tree
  EXPECT_NE(blackboard[1].find("cycles_done"), std::string::npos);

  // Serving never stopped the tree: it is still running, until our SIGTERM halts it.
  EXPECT_FALSE(run_->exited()) << run_->err();
  const int wait_status = run_->stop();
  EXPECT_TRUE(WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 1) << "wait status " << wait_status;
  EXPECT_NE(run_->err().find("interrupted by SIGTERM"), std::string::npos) << run_->err();
}

TEST(CliGroot2Errors, PortInUseExitsWithTwoNamingThePort) {
  // Hold PORT with a plain TCP listener, as another program (or a second run) would.
  const int holder = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  socklen_t length = sizeof(address);
  ASSERT_EQ(::bind(holder, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
  ASSERT_EQ(::listen(holder, 1), 0);
  ASSERT_EQ(::getsockname(holder, reinterpret_cast<sockaddr*>(&address), &length), 0);
  const std::string port = std::to_string(ntohs(address.sin_port));

  const auto tree = tempPath("quick.xml");
  std::ofstream(tree) << "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><AlwaysSuccess/></BehaviorTree></root>\n";
  const auto result = runServotree("run '" + tree.string() + "' --groot2 " + port);
  ::close(holder);
  std::filesystem::remove(tree);
  EXPECT_EQ(result.exit_code, 2) << result.out;
  EXPECT_NE(result.err.find("cannot listen on TCP port " + port), std::string::npos) << result.err;
  EXPECT_EQ(result.out.find("status:"), std::string::npos) << "the tree must not run: " << result.out;
}

TEST(CliGroot2Errors, PortOutOfRangeExitsWithTwo) {
  const auto tree = tempPath("range.xml");
  std::ofstream(tree) << "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><AlwaysSuccess/></BehaviorTree></root>\n";
  for (const char* port : {"0", "65535", "99999999999"}) {
    const auto result = runServotree("run '" + tree.string() + "' --groot2 " + port);
    EXPECT_EQ(result.exit_code, 2) << port;
    EXPECT_NE(result.err.find("--groot2 needs a TCP port from 1 to 65534, got '" + std::string(port) + "'"), std::string::npos)
        << result.err;
  }
  std::filesystem::remove(tree);
}

}  // namespace
