#include "tla_core/tla/learner.h"

#include "tla_core/common/error.h"

namespace tla {

const char* const kNoAsyncMode =
    "async: the tabular agents learn from each step itself; expected a network algorithm (tla, td3, td3_ea, temporl)";

void Learner::store(const StepRecord&) { throw InvalidInput(kNoAsyncMode); }

void Learner::update_once() { throw InvalidInput(kNoAsyncMode); }

}  // namespace tla
