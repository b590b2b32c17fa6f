// Batched real FFTs (FFTW3): one amplitude spectrum per cell signal, planned once.
#pragma once

#include <fftw3.h>

namespace divertrack {

class SpectrumBank {
 public:
  SpectrumBank() = default;
  // Plans `signals` transforms of `fft_size` real samples. Allocation and planning happen
  // here only; Execute() allocates nothing.
  SpectrumBank(int signals, int fft_size);
  ~SpectrumBank();
  SpectrumBank(const SpectrumBank &) = delete;
  SpectrumBank &operator=(const SpectrumBank &) = delete;
  SpectrumBank(SpectrumBank &&other) noexcept;
  SpectrumBank &operator=(SpectrumBank &&other) noexcept;

  int fft_size() const { return fft_size_; }
  int bins() const { return fft_size_ / 2 + 1; }  // DC .. Nyquist

  double *input(int signal) { return input_ + static_cast<long>(signal) * fft_size_; }
  void Execute();
  // |X_k|^2 for k = 0 .. bins()-1.
  void Power(int signal, double *power) const;

 private:
  void Release();

  int signals_ = 0, fft_size_ = 0;
  double *input_ = nullptr;
  fftw_complex *output_ = nullptr;
  fftw_plan plan_ = nullptr;
};

}  // namespace divertrack
