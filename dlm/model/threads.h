#pragma once
// Thread settings for LibTorch on a small CPU. OpenBLAS's own threads fight
// LibTorch's OpenMP threads (DESIGN.md: 3x slower with both at 2), so BLAS
// runs on one thread and LibTorch owns the parallelism. OpenBLAS reads
// OPENBLAS_NUM_THREADS when it is loaded, before main(); this calls its
// openblas_set_num_threads() at run time instead, when that symbol exists.

namespace s2t::dlm::model {

/// One BLAS thread; `torch_threads` intra-op threads for LibTorch (<= 0: keep
/// LibTorch's default). Returns true when OpenBLAS was found and set.
bool configureThreads(int torch_threads);

}  // namespace s2t::dlm::model
