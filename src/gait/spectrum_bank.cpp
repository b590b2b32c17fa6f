#include "gait/spectrum_bank.h"

#include <mutex>
#include <new>
#include <utility>

namespace divertrack {

namespace {
// FFTW's planner is not thread-safe; only fftw_execute is. Several elements (or pipelines)
// may negotiate caps at once, so planning and destruction are serialised here.
std::mutex &PlannerMutex() {
  static std::mutex m;
  return m;
}
}  // namespace

SpectrumBank::SpectrumBank(int signals, int fft_size) : signals_(signals), fft_size_(fft_size) {
  if (signals <= 0 || fft_size < 2) {
    signals_ = fft_size_ = 0;
    return;
  }
  const int bins = fft_size / 2 + 1;
  std::lock_guard<std::mutex> lock(PlannerMutex());
  input_ = fftw_alloc_real(static_cast<size_t>(signals) * fft_size);
  output_ = fftw_alloc_complex(static_cast<size_t>(signals) * bins);
  if (!input_ || !output_)
    throw std::bad_alloc();
  int n[] = {fft_size};
  plan_ = fftw_plan_many_dft_r2c(1, n, signals, input_, nullptr, 1, fft_size, output_, nullptr, 1,
                                 bins, FFTW_ESTIMATE);
  for (long i = 0; i < static_cast<long>(signals) * fft_size; ++i)
    input_[i] = 0.0;
}

SpectrumBank::~SpectrumBank() {
  Release();
}

SpectrumBank::SpectrumBank(SpectrumBank &&o) noexcept {
  *this = std::move(o);
}

SpectrumBank &SpectrumBank::operator=(SpectrumBank &&o) noexcept {
  if (this != &o) {
    Release();
    std::swap(signals_, o.signals_);
    std::swap(fft_size_, o.fft_size_);
    std::swap(input_, o.input_);
    std::swap(output_, o.output_);
    std::swap(plan_, o.plan_);
  }
  return *this;
}

void SpectrumBank::Release() {
  if (!plan_ && !input_ && !output_)
    return;
  std::lock_guard<std::mutex> lock(PlannerMutex());
  if (plan_)
    fftw_destroy_plan(plan_);
  fftw_free(input_);
  fftw_free(output_);
  plan_ = nullptr;
  input_ = nullptr;
  output_ = nullptr;
  signals_ = fft_size_ = 0;
}

void SpectrumBank::Execute() {
  if (plan_)
    fftw_execute(plan_);
}

void SpectrumBank::Power(int signal, double *power) const {
  const fftw_complex *x = output_ + static_cast<long>(signal) * bins();
  for (int k = 0; k < bins(); ++k)
    power[k] = x[k][0] * x[k][0] + x[k][1] * x[k][1];
}

}  // namespace divertrack
