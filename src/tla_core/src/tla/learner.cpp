#include "tla_core/tla/learner.h"

#include "tla_core/common/error.h"

namespace tla {

const char* const kNoAsyncMode =
    "sync: the tabular agents have no asynchronous mode (they learn from each step itself); expected sync=true, or a "
    "network algorithm (tla, td3, td3_ea, temporl)";

void Learner::store(const StepRecord&) { throw InvalidInput(kNoAsyncMode); }

void Learner::update_once() { throw InvalidInput(kNoAsyncMode); }

void Learner::check_values(const StepRecord&) const { throw InvalidInput(kNoAsyncMode); }

}  // namespace tla
