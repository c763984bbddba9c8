// Groot2Publisher in a build without ZeroMQ (cppzmq-dev): the type exists so that programs
// link, and creating one says what is missing.
#include "servotree/bt/errors.hpp"
#include "servotree/bt/loggers/groot2_publisher.hpp"

namespace servotree::bt {

struct Groot2Publisher::Impl {};

Groot2Publisher::Groot2Publisher(Tree&, unsigned) {
  throw RuntimeError("Groot2 publisher: this servotree was built without ZeroMQ (install cppzmq-dev and libzmq3-dev, "
                     "then configure again)");
}
Groot2Publisher::~Groot2Publisher() = default;
unsigned Groot2Publisher::port() const { return 0; }
std::uint64_t Groot2Publisher::requestsServed() const { return 0; }

}  // namespace servotree::bt
