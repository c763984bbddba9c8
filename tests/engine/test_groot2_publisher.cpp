// The Groot2 publisher, seen from a ZeroMQ client as Groot2 sees it: replies checked against
// the protocol's layout (22-byte header echoing the request, then the payload), statuses of a
// ticking tree, the blackboard as MessagePack, and clients that send garbage or leave.
#include <gtest/gtest.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <set>
#include <string>
#include <vector>
#include <zmq.hpp>

#include "groot2_test_client.hpp"
#include "servotree/bt/loggers/groot2_publisher.hpp"
#include "test_helpers.hpp"

namespace servotree::bt {
namespace {

using groot2_tests::Groot2Client;
using groot2_tests::header;
using groot2_tests::statusesOf;
using testing::CountingAction;
using testing::NodeTest;

/// The reply header must echo protocol, type and id, then carry a 16-byte tree id.
void expectReplyHeader(const std::string& reply, char type, std::uint32_t id) {
  ASSERT_EQ(reply.size(), 22u);
  EXPECT_EQ(reply.substr(0, 6), header(type, id));
}

class Groot2Publishing : public NodeTest {
 protected:
  /// A publisher on a free pair of ports (tests may run side by side).
  std::unique_ptr<Groot2Publisher> publish(Tree& tree) {
    for (unsigned attempt = 0; attempt < 50; ++attempt) {
      const unsigned port = 20000 + (unsigned(::getpid()) * 7 + attempt * 2) % 20000;
      try {
        return std::make_unique<Groot2Publisher>(tree, port);
      } catch (const RuntimeError&) {
      }
    }
    throw std::runtime_error("no free port pair for the publisher");
  }
};

TEST_F(Groot2Publishing, FullTreeReplyIsTheTreeWithTheUidOfEveryNode) {
  Tree tree = load("<Sequence name=\"seq\"><Counting name=\"work\"/><SubTree ID=\"Inner\" name=\"inner\"/></Sequence>"
                   "</BehaviorTree><BehaviorTree ID=\"Inner\"><AlwaysSuccess name=\"ok\"/>");
  auto publisher = publish(tree);
  Groot2Client client(publisher->port());
  const auto reply = client.request({header('T', 77)});
  ASSERT_EQ(reply.size(), 2u);
  expectReplyHeader(reply[0], 'T', 77);

  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(reply[1].c_str()), tinyxml2::XML_SUCCESS) << reply[1];
  std::set<int> uids;
  int trees = 0;
  for (auto* bt = doc.RootElement()->FirstChildElement("BehaviorTree"); bt; bt = bt->NextSiblingElement("BehaviorTree")) {
    ++trees;
    std::vector<const tinyxml2::XMLElement*> pending{bt->FirstChildElement()};
    while (!pending.empty()) {
      const auto* element = pending.back();
      pending.pop_back();
      uids.insert(element->IntAttribute("_uid", -1));
      for (auto* child = element->FirstChildElement(); child; child = child->NextSiblingElement()) pending.push_back(child);
    }
  }
  EXPECT_EQ(trees, 2);
  std::set<int> expected;
  tree.applyVisitor([&](const TreeNode& node) { expected.insert(node.uid()); });
  EXPECT_EQ(uids, expected);
  EXPECT_NE(reply[1].find("<SubTree name=\"inner\""), std::string::npos);
  EXPECT_NE(reply[1].find("<TreeNodesModel>"), std::string::npos);
  EXPECT_NE(reply[1].find("ID=\"Counting\""), std::string::npos);
}

TEST_F(Groot2Publishing, StatusReplyFollowsATickingTree) {
  Tree tree = load("<Sequence name=\"seq\"><Counting name=\"work\" running_ticks=\"1\"/></Sequence>");
  auto publisher = publish(tree);
  Groot2Client client(publisher->port());
  const auto uid_of = [&](const std::string& name) { return node(tree, name).uid(); };

  auto reply = client.request({header('S', 1)});
  ASSERT_EQ(reply.size(), 2u);
  expectReplyHeader(reply[0], 'S', 1);
  ASSERT_EQ(reply[1].size(), 3 * tree.nodeCount());
  EXPECT_EQ(statusesOf(reply[1]).at(uid_of("work")), 0);  // IDLE

  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  reply = client.request({header('S', 2)});
  EXPECT_EQ(statusesOf(reply[1]).at(uid_of("seq")), 1);  // RUNNING
  EXPECT_EQ(statusesOf(reply[1]).at(uid_of("work")), 1);

  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  // Finished nodes are reset: back to IDLE from SUCCESS is 10 + 2, so Groot2 can show the result.
  reply = client.request({header('S', 3)});
  EXPECT_EQ(statusesOf(reply[1]).at(uid_of("seq")), 12);  // the tree resets a root that finished
  EXPECT_EQ(statusesOf(reply[1]).at(uid_of("work")), 12);
}

TEST_F(Groot2Publishing, BlackboardReplyIsMessagePackOfTheNamedInstances) {
  auto bb = Blackboard::create();
  bb->set("n", 3);
  Tree tree = load("<AlwaysSuccess/>", bb);
  auto publisher = publish(tree);
  Groot2Client client(publisher->port());
  const std::string main_id = tree.subtrees().front().tree_id;
  const auto reply = client.request({header('B', 9), main_id + ";NoSuchTree"});
  ASSERT_EQ(reply.size(), 2u);
  expectReplyHeader(reply[0], 'B', 9);
  // {main_id: {"n": 3}}: fixmap(1), fixstr, fixmap(1), fixstr "n", positive fixint 3.
  std::string expected{char(0x81), char(0xA0 | main_id.size())};
  expected += main_id;
  expected += {char(0x81), char(0xA1), 'n', char(3)};
  EXPECT_EQ(reply[1], expected);
}

TEST_F(Groot2Publishing, GarbageAndUnsupportedRequestsGetErrorRepliesAndServingGoesOn) {
  Tree tree = load("<AlwaysSuccess/>");
  auto publisher = publish(tree);
  Groot2Client client(publisher->port());
  EXPECT_EQ(client.request({"abc"}).at(0), "error");
  EXPECT_EQ(client.request({std::string(300, '\xff')}).at(0), "error");
  EXPECT_EQ(client.request({header('?', 5)}).at(0), "error");
  const auto hook = client.request({header('I', 6), "{\"uid\":1}"});
  ASSERT_EQ(hook.size(), 2u);
  EXPECT_EQ(hook[0], "error");
  EXPECT_NE(hook[1].find("breakpoints"), std::string::npos);
  EXPECT_EQ(client.request({header('B', 7)}).at(0), "error");  // no names part
  // What Groot2 sends when it connects or leaves is answered.
  EXPECT_EQ(client.request({header('D', 8)}).at(1), "[]");
  EXPECT_EQ(client.request({header('A', 9)}).size(), 1u);
  const auto status = client.request({header('S', 10)});
  ASSERT_EQ(status.size(), 2u);
  expectReplyHeader(status[0], 'S', 10);
}

TEST_F(Groot2Publishing, ClientsThatLeaveMidRequestDoNotStallTheTree) {
  Tree tree = load("<Repeat num_cycles=\"200\"><AlwaysSuccess/></Repeat>");
  auto publisher = publish(tree);
  {
    // Sends a request and leaves without reading the reply; another sends a partial
    // multipart message and leaves.
    zmq::context_t context;
    zmq::socket_t rude(context, zmq::socket_type::req);
    rude.set(zmq::sockopt::linger, 0);
    rude.connect("tcp://127.0.0.1:" + std::to_string(publisher->port()));
    rude.send(zmq::buffer(header('T', 1)));
    zmq::socket_t partial(context, zmq::socket_type::dealer);
    partial.set(zmq::sockopt::linger, 0);
    partial.connect("tcp://127.0.0.1:" + std::to_string(publisher->port()));
    partial.send(zmq::buffer(std::string("\x02S")), zmq::send_flags::sndmore);
  }
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
  Groot2Client client(publisher->port());
  EXPECT_EQ(client.request({header('S', 2)}).size(), 2u);
}

TEST_F(Groot2Publishing, APortInUseIsAClearError) {
  Tree tree = load("<AlwaysSuccess/>");
  auto first = publish(tree);
  Tree other = load("<AlwaysSuccess/>");
  try {
    Groot2Publisher second(other, first->port());
    FAIL() << "expected an error";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot listen on TCP port " + std::to_string(first->port())), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace servotree::bt
