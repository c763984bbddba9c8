#include "sim_host.hpp"

#include <stdexcept>

namespace servotree::cli {

namespace {
SimEpisodeFactory& factorySlot() {
  static SimEpisodeFactory factory;
  return factory;
}
}  // namespace

bool registerSimEpisodeFactory(SimEpisodeFactory factory) {
  factorySlot() = std::move(factory);
  return true;
}

std::unique_ptr<SimEpisode> makeSimEpisode(const SimRunOptions& options) {
  if (!factorySlot()) throw std::runtime_error("this servotree was built without the simulation; --sim is not available");
  return factorySlot()(options);
}

}  // namespace servotree::cli
