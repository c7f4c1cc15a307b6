#include "dlm/model/threads.h"

#include <dlfcn.h>
#include <torch/torch.h>

namespace s2t::dlm::model {

bool configureThreads(int torch_threads) {
  using SetThreads = void (*)(int);
  auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (set) set(1);
  if (torch_threads > 0) at::set_num_threads(torch_threads);
  return set != nullptr;
}

}  // namespace s2t::dlm::model
