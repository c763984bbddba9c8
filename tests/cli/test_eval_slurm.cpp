// The sharded evaluation through a real Slurm (docs/eval.md, "On a Slurm cluster"): the test
// starts munged, slurmctld and slurmd on this machine, as processes of its own with a
// configuration, key and state in a scratch folder, submits scripts/slurm/eval_array.sh (a job
// array of two shards and a merge job depending on them), and compares the merged result with
// a local run. Where a single-node Slurm cannot start (not root, Slurm or munge not installed,
// a daemon that exits) the test says why and is skipped.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "eval/eval_test_util.hpp"

namespace fs = std::filesystem;

namespace {

using servotree::eval_tests::readText;
using servotree::eval_tests::rowsWithoutWallTime;
using Shell = servotree::test::CliRun;

Shell shell(const std::string& command) { return servotree::test::runShell(command); }



// A daemon run in the foreground as a child of the test; stopped (SIGTERM, then waited for)
// when the test ends.
class Daemon {
 public:
  Daemon(const std::vector<std::string>& argv, const fs::path& log, const std::string& slurm_conf) {
    pid_ = fork();
    if (pid_ == 0) {
      setenv("SLURM_CONF", slurm_conf.c_str(), 1);
      FILE* out = freopen(log.c_str(), "w", stdout);
      (void)out;
      dup2(fileno(stdout), 2);
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  ~Daemon() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }
  bool running() const { return pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0; }

 private:
  pid_t pid_ = -1;
};

std::string whySlurmCannotStart() {
  if (geteuid() != 0) return "not root: slurmd must run as root to start jobs as their user";
  for (const char* tool : {"/usr/sbin/munged", "/usr/sbin/slurmctld", "/usr/sbin/slurmd", "/usr/bin/sbatch", "/usr/bin/squeue"})
    if (!fs::exists(tool)) return std::string(tool) + " is not installed (Debian: apt-get install slurm-wlm munge)";
  return "";
}

}  // namespace

TEST(EvalSlurm, JobArrayOfShardsAndMergeJobGiveTheLocalResult) {
  if (const std::string why = whySlurmCannotStart(); !why.empty()) GTEST_SKIP() << why;
  const fs::path t = fs::path(SERVOTREE_BINARY_DIR) / "test_eval_slurm_tmp";
  fs::remove_all(t);
  fs::create_directories(t / "state");
  fs::create_directories(t / "spool");
  const std::string hostname = shell("hostname -s").output;
  const std::string host = hostname.substr(0, hostname.find('\n'));
  {
    std::ofstream key(t / "munge.key", std::ios::binary);
    std::ifstream random("/dev/urandom", std::ios::binary);
    std::array<char, 1024> bytes;
    random.read(bytes.data(), bytes.size());
    key.write(bytes.data(), bytes.size());
  }
  fs::permissions(t / "munge.key", fs::perms::owner_read);
  // Ports of the test's own (the default 6817/6818 may belong to a real Slurm on this machine).
  const std::string conf = (t / "slurm.conf").string();
  std::ofstream(conf) << "ClusterName=servotreetest\nSlurmctldHost=" << host
                      << "\nSlurmctldPort=16817\nSlurmdPort=16818\nAuthType=auth/munge\nAuthInfo=socket="
                      << (t / "munge.sock").string()
                      << "\nCredType=cred/munge\nSlurmUser=root\nSlurmdUser=root\nStateSaveLocation=" << (t / "state").string()
                      << "\nSlurmdSpoolDir=" << (t / "spool").string() << "\nSlurmctldPidFile=" << (t / "slurmctld.pid").string()
                      << "\nSlurmdPidFile=" << (t / "slurmd.pid").string() << "\nSlurmctldLogFile="
                      << (t / "slurmctld.log").string() << "\nSlurmdLogFile=" << (t / "slurmd.log").string()
                      << "\nProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nSelectType=select/cons_tres\n"
                         "SelectTypeParameters=CR_Core\nSchedulerType=sched/builtin\nReturnToService=2\nMpiDefault=none\n"
                         "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
                         "NodeName="
                      << host << " CPUs=2 State=UNKNOWN\nPartitionName=test Nodes=" << host
                      << " Default=YES MaxTime=INFINITE State=UP\n";
  const std::string env = "SLURM_CONF='" + conf + "' ";

  Daemon munged({"/usr/sbin/munged", "-F", "-f", "--socket=" + (t / "munge.sock").string(),
                 "--key-file=" + (t / "munge.key").string(), "--pid-file=" + (t / "munged.pid").string(),
                 "--log-file=" + (t / "munged.log").string(), "--seed-file=" + (t / "munged.seed").string()},
                t / "munged.out", conf);
  // Waiting for a daemon to come up is polling, not a timed assertion: the limit only keeps a
  // broken machine from hanging the suite.
  auto waitFor = [](const std::function<bool()>& ready) {
    for (int i = 0; i < 600 && !ready(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    return ready();
  };
  if (!waitFor([&] { return fs::exists(t / "munge.sock") || !munged.running(); }) || !munged.running())
    GTEST_SKIP() << "munged did not start: " << readText(t / "munged.out") << readText(t / "munged.log");
  Daemon slurmctld({"/usr/sbin/slurmctld", "-D", "-i", "-f", conf}, t / "slurmctld.out", conf);
  Daemon slurmd({"/usr/sbin/slurmd", "-D", "-f", conf}, t / "slurmd.out", conf);
  const bool idle = waitFor([&] {
    return !slurmctld.running() || !slurmd.running() || shell(env + "sinfo -h -o %t").output.find("idle") == 0;
  });
  if (!idle || !slurmctld.running() || !slurmd.running())
    GTEST_SKIP() << "single-node Slurm did not come up: " << readText(t / "slurmctld.out") << readText(t / "slurmctld.log")
                 << readText(t / "slurmd.out") << readText(t / "slurmd.log");

  const std::string eval_args = "--tree '" + std::string(SERVOTREE_SOURCE_DIR) + "/tests/cli/eval/one_block.xml'"
                                " --scene shape_sorting --seeds 4 --demos '" + std::string(EVAL_TEST_POOL) +
                                "' --variant rep:distance=reprojection --variant rnd:distance=random";
  const fs::path out = t / "cluster";
  const Shell submit = shell(env + "'" + std::string(SERVOTREE_SOURCE_DIR) + "/scripts/slurm/eval_array.sh' --shards 2 --out '" +
                             out.string() + "' --servotree '" + std::string(SERVOTREE_EXE) + "' -- " + eval_args);
  ASSERT_EQ(submit.status, 0) << submit.output;
  ASSERT_NE(submit.output.find("merge job"), std::string::npos) << submit.output;
  bool finished = false;
  for (int i = 0; i < 20 && !finished; ++i)  // up to 20 x 60 s: two short episodes per shard
    finished = waitFor([&] { return shell(env + "squeue -h").output.empty(); });
  ASSERT_TRUE(finished) << shell(env + "squeue").output;
  ASSERT_TRUE(fs::exists(out / "merged" / "summary.json")) << shell("cat '" + out.string() + "'/*.out").output;

  const fs::path local = t / "local";
  const Shell run = shell("'" + std::string(SERVOTREE_EXE) + "' eval " + eval_args + " --out '" + local.string() + "' -j 2");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_EQ(rowsWithoutWallTime(out / "merged"), rowsWithoutWallTime(local));
  EXPECT_EQ(nlohmann::json::parse(readText(out / "merged" / "summary.json"))["variants"],
            nlohmann::json::parse(readText(local / "summary.json"))["variants"]);
}
