#include "tla_core/tla/learner.h"

#include "tla_core/common/error.h"

namespace tla {

namespace {

constexpr const char* kOnlineOnly =
    "async: the tabular agents learn from each step itself; expected a network algorithm (tla, td3, td3_ea, temporl)";

}  // namespace

void Learner::store(const StepRecord&) { throw InvalidInput(kOnlineOnly); }

void Learner::update_once() { throw InvalidInput(kOnlineOnly); }

}  // namespace tla
