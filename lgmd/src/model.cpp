// The C-LGMD core: two fused row passes per frame over integer P rows.
//
// Why two passes: omega (grouping) needs max|Ce| of the whole frame before
// any G value is known. Storing S as float would cost 4 bytes per pixel; the
// board cannot spare that beside its camera buffers, so pass 1 finds max|Ce|
// (and the FFI sum) and pass 2 recomputes S, Ce and sums G~ per subfield. Each
// pass streams rows through small rings (5 rows of P_{f-1}, 3 rows of S), so
// the working set stays in cache (or in the board's SRAM).
//
// The 5x5 inhibition mask of seed eq. 3 has five distinct weights by
// distance; P_{f-1} is an integer, so the five ring sums are exact (small
// integers in float) and I costs five multiplications per pixel. Every inner
// loop runs over plain float rows so that the compiler vectorises it.
#include <cmath>
#include <cstring>

#include "lgmd/model.hpp"
#include "lgmd/portable_math.hpp"

namespace lgmd::detail {

namespace {

// Seed eq. 3: 0.25 * 1/distance, centre 0. Sum of the mask: 3.455.
constexpr float kWAxial1 = 0.25f * 1.0f;                 // distance 1 (4 cells)
constexpr float kWDiag = 0.25f * 0.70710678118654752f;    // sqrt 2     (4 cells)
constexpr float kWAxial2 = 0.25f * 0.5f;                  // distance 2 (4 cells)
constexpr float kWKnight = 0.25f * 0.44721359549995794f;  // sqrt 5     (8 cells)
constexpr float kWCorner = 0.25f * 0.35355339059327376f;  // sqrt 8     (4 cells)

constexpr int kPRing = 5;
constexpr int kSRing = 3;

inline int ring_slot(int row, int ring) { return (row % ring + ring) % ring; }

}  // namespace

// On x86-64 hosts the row loops are also compiled for AVX2+FMA and picked at
// load time (GCC function multi-versioning); the board build is unaffected.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define LGMD_ROW_KERNEL __attribute__((target_clones("arch=haswell", "default")))
#else
#define LGMD_ROW_KERNEL
#endif

namespace {

}  // namespace

bool Core::configure(const Params& params, uint16_t width, uint16_t height) {
  configured_ = false;
  if (width == 0 || height == 0) {
    error_ = "image size must be at least 1x1";
    return false;
  }
  if (width > st_.max_w || height > st_.max_h) {
    error_ = "image size above the model's compile-time maximum";
    return false;
  }
  if (const char* bad = check_params(params)) {
    error_ = bad;
    return false;
  }
  params_ = params;
  w_ = width;
  h_ = height;
  // Subfield boundaries per row: Left is [0, left_end), Right [right_begin, w).
  for (uint32_t y = 0; y < h_; ++y) {
    uint32_t left_end = 0;
    while (left_end < w_ && subfield_of(left_end, y, w_, h_) == Subfield::left) ++left_end;
    uint32_t right_begin = w_;
    while (right_begin > left_end && subfield_of(right_begin - 1, y, w_, h_) == Subfield::right)
      --right_begin;
    st_.row_left_end[y] = static_cast<uint16_t>(left_end);
    st_.row_right_begin[y] = static_cast<uint16_t>(right_begin);
    // Self-check: the middle must be all Up (top half) or all Down.
    const Subfield middle = (2 * y + 1 < h_) ? Subfield::up : Subfield::down;
    for (uint32_t x = left_end; x < right_begin; ++x) {
      if (subfield_of(x, y, w_, h_) != middle) {
        error_ = "internal: subfields are not contiguous per row";
        return false;
      }
    }
  }
  configured_ = true;
  error_ = "";
  reset();
  return true;
}

void Core::reset() {
  have_frame_ = false;
  newest_ = 0;
  for (float& k : kbar_hist_) k = 0.0f;
  kbar_head_ = 0;
  frame_count_ = 0;
  result_ = FrameResult{};
}

void Core::copy_input_row(int y, const uint8_t* in, uint32_t stride, uint32_t step,
                          uint8_t* dst) {
  const uint8_t* src = in + static_cast<size_t>(y) * stride;
  if (step == 1) {
    std::memcpy(dst, src, w_);
  } else {
    for (uint32_t x = 0; x < w_; ++x) dst[x] = src[static_cast<size_t>(x) * step];
  }
}

LGMD_ROW_KERNEL void Core::compute_p_prev_row(int y, float* dst) {
  // dst: w + 4 entries, two zero columns each side (zero borders).
  dst[0] = dst[1] = 0.0f;
  dst[w_ + 2] = dst[w_ + 3] = 0.0f;
  if (y < 0 || y >= h_) {
    for (uint32_t x = 0; x < w_; ++x) dst[x + 2] = 0.0f;
    return;
  }
  const size_t off = static_cast<size_t>(y) * w_;
  const uint8_t* __restrict l1 = st_.lum[newest_] + off;       // L_{f-1}
  const uint8_t* __restrict l2 = st_.lum[newest_ ^ 1] + off;   // L_{f-2}
  float* __restrict out = dst + 2;
  const uint32_t w = w_;
  for (uint32_t x = 0; x < w; ++x) out[x] = static_cast<float>(int{l1[x]} - int{l2[x]});
}

LGMD_ROW_KERNEL void Core::compute_s_row(int y, const uint8_t* in, uint32_t stride, uint32_t step,
                         float* dst) {
  // dst: w + 2 entries, one zero column each side.
  dst[0] = 0.0f;
  dst[w_ + 1] = 0.0f;
  float* __restrict out = dst + 1;
  if (y >= h_) {
    std::memset(out, 0, sizeof(float) * w_);
    return;
  }
  const size_t pad = static_cast<size_t>(st_.max_w) + 4;
  const float* __restrict pm2 = st_.p_prev_rows + pad * ring_slot(y - 2, kPRing);
  const float* __restrict pm1 = st_.p_prev_rows + pad * ring_slot(y - 1, kPRing);
  const float* __restrict p0 = st_.p_prev_rows + pad * ring_slot(y, kPRing);
  const float* __restrict pp1 = st_.p_prev_rows + pad * ring_slot(y + 1, kPRing);
  const float* __restrict pp2 = st_.p_prev_rows + pad * ring_slot(y + 2, kPRing);
  float* __restrict a = st_.col_a;
  float* __restrict b = st_.col_b;
  const uint32_t n = static_cast<uint32_t>(w_) + 4;
  for (uint32_t i = 0; i < n; ++i) {
    a[i] = pm1[i] + pp1[i];
    b[i] = pm2[i] + pp2[i];
  }
  // P_f of this row (the input may be interleaved, e.g. YUV422 with step 2).
  const uint8_t* __restrict src = in + static_cast<size_t>(y) * stride;
  const uint8_t* __restrict l1 = st_.lum[newest_] + static_cast<size_t>(y) * w_;
  float* __restrict pnow = st_.p_now;
  const uint32_t w = w_;
  if (step == 1) {
    for (uint32_t x = 0; x < w; ++x) pnow[x] = static_cast<float>(int{src[x]} - int{l1[x]});
  } else {
    for (uint32_t x = 0; x < w; ++x)
      pnow[x] = static_cast<float>(int{src[static_cast<size_t>(x) * step]} - int{l1[x]});
  }
  const float wi = params_.w_i;
  const float w1 = wi * kWAxial1, wd = wi * kWDiag, w2 = wi * kWAxial2, wk = wi * kWKnight,
              wc = wi * kWCorner;
  const float* __restrict ac = a + 2;  // column x of the image
  const float* __restrict bc = b + 2;
  const float* __restrict pc = p0 + 2;
  const int wn = static_cast<int>(w);
  for (int x = 0; x < wn; ++x) {
    const float axial1 = ac[x] + pc[x - 1] + pc[x + 1];
    const float diag = ac[x - 1] + ac[x + 1];
    const float axial2 = bc[x] + pc[x - 2] + pc[x + 2];
    const float knight = ac[x - 2] + ac[x + 2] + bc[x - 1] + bc[x + 1];
    const float corner = bc[x - 2] + bc[x + 2];
    const float inhibition = w1 * axial1 + wd * diag + w2 * axial2 + wk * knight + wc * corner;
    out[x] = pnow[x] - inhibition;
  }
}

LGMD_ROW_KERNEL void Core::run_pass(const uint8_t* in, uint32_t stride, uint32_t step, bool second,
                    float inv_omega, PassOutput& out) {
  const size_t pad_p = static_cast<size_t>(st_.max_w) + 4;
  const size_t pad_s = static_cast<size_t>(st_.max_w) + 2;
  for (size_t i = 0; i < pad_p * kPRing; ++i) st_.p_prev_rows[i] = 0.0f;
  for (size_t i = 0; i < pad_s * kSRing; ++i) st_.s_rows[i] = 0.0f;
  const float ninth = 1.0f / 9.0f;
  const float c_de = params_.c_de, t_de = params_.t_de;
  float max_abs_ce = 0.0f;
  uint64_t sum_abs_p = 0;
  double sub[4] = {0.0, 0.0, 0.0, 0.0};
  const int h = h_;
  const bool keep = st_.s_frame != nullptr;
  // Sums G~ of row g into the subfield totals; gv = (S*Ce) * (1/omega) on
  // both storage paths, so they agree bit for bit.
  const auto sum_row = [&](int g, const float* s_times_ce) {
    float* grow = st_.g_row;
    for (uint32_t x = 0; x < w_; ++x) {
      const float gv = s_times_ce[x] * inv_omega;
      grow[x] = (gv * c_de >= t_de) ? std::fabs(gv) : 0.0f;
    }
    const uint32_t le = st_.row_left_end[g], rb = st_.row_right_begin[g];
    float left = 0.0f, middle = 0.0f, right = 0.0f;
    for (uint32_t x = 0; x < le; ++x) left += grow[x];
    for (uint32_t x = le; x < rb; ++x) middle += grow[x];
    for (uint32_t x = rb; x < w_; ++x) right += grow[x];
    sub[static_cast<int>(Subfield::left)] += static_cast<double>(left);
    sub[static_cast<int>(Subfield::right)] += static_cast<double>(right);
    sub[static_cast<int>(2 * g + 1 < h ? Subfield::up : Subfield::down)] +=
        static_cast<double>(middle);
  };
  if (keep && second) {
    // Pass 1 kept S*Ce: what is left is the input copy and the G sums.
    for (int r = 0; r < h; ++r) {
      copy_input_row(r, in, stride, step, st_.lum[newest_ ^ 1] + static_cast<size_t>(r) * w_);
      sum_row(r, st_.s_frame + pad_s * static_cast<size_t>(r));
    }
  }
  for (int r = 0; r <= h + 2 && !(keep && second); ++r) {
    // 1. P_{f-1} row r into its ring slot.
    float* prow = st_.p_prev_rows + pad_p * ring_slot(r, kPRing);
    compute_p_prev_row(r, prow);
    if (r < h) {
      if (!second) {
        // Exact: |P| <= 255 per cell, so a row of up to 4096 sums below 2^24.
        float row_sum = 0.0f;
        for (uint32_t x = 0; x < w_; ++x) row_sum += std::fabs(prow[x + 2]);
        sum_abs_p += static_cast<uint64_t>(row_sum);
      } else {
        // L_{f-2} row r is dead from here on: it becomes L_f (the next L_{f-1}).
        copy_input_row(r, in, stride, step, st_.lum[newest_ ^ 1] + static_cast<size_t>(r) * w_);
      }
    }
    // 2. S row r - 2 (needs P rows r-4 .. r).
    const int s = r - 2;
    if (s < 0 || s > h) continue;
    compute_s_row(s, in, stride, step, st_.s_rows + pad_s * ring_slot(s, kSRing));
    // 3. Ce (and G) of row s - 1 (needs S rows s-2 .. s).
    const int g = s - 1;
    if (g < 0) continue;
    const float* sm = st_.s_rows + pad_s * ring_slot(g - 1, kSRing);
    const float* s0 = st_.s_rows + pad_s * ring_slot(g, kSRing);
    const float* sp = st_.s_rows + pad_s * ring_slot(g + 1, kSRing);
    float* col = st_.ce_col;
    const uint32_t n = static_cast<uint32_t>(w_) + 2;
    for (uint32_t i = 0; i < n; ++i) col[i] = sm[i] + s0[i] + sp[i];
    // S*Ce of the row: into the kept frame (keep_s) or a scratch row.
    float* prod = keep ? st_.s_frame + pad_s * static_cast<size_t>(g) : st_.g_row;
    float row_max = 0.0f;
    for (uint32_t x = 0; x < w_; ++x) {
      const float ce = (col[x] + col[x + 1] + col[x + 2]) * ninth;
      const float mag = std::fabs(ce);
      row_max = mag > row_max ? mag : row_max;
      prod[x] = s0[x + 1] * ce;
    }
    if (!second) {
      max_abs_ce = row_max > max_abs_ce ? row_max : max_abs_ce;
    } else {
      sum_row(g, prod);  // reads g_row and overwrites it in place: same index x
    }
  }
  out.max_abs_ce = max_abs_ce;
  out.sum_abs_p_prev = static_cast<double>(sum_abs_p);
  for (int i = 0; i < 4; ++i) out.sub[i] = sub[i];
}

const FrameResult& Core::process(const uint8_t* luminance, uint32_t stride_bytes,
                                 uint32_t pixel_step_bytes) {
  if (!configured_ || luminance == nullptr || pixel_step_bytes == 0 ||
      stride_bytes < (static_cast<uint32_t>(w_) - 1) * pixel_step_bytes + 1) {
    ++faults_;
    return result_;
  }
  if (!have_frame_) {
    // No predecessor: L_{f-1} = L_{f-2} = L_0, so P_0 = P_{-1} = 0.
    for (int y = 0; y < h_; ++y) {
      copy_input_row(y, luminance, stride_bytes, pixel_step_bytes,
                     st_.lum[0] + static_cast<size_t>(y) * w_);
    }
    std::memcpy(st_.lum[1], st_.lum[0], static_cast<size_t>(w_) * h_);
    newest_ = 0;
    have_frame_ = true;
  }
  PassOutput first{};
  run_pass(luminance, stride_bytes, pixel_step_bytes, false, 0.0f, first);
  const float omega = params_.delta_c + first.max_abs_ce / params_.c_w;
  PassOutput second{};
  run_pass(luminance, stride_bytes, pixel_step_bytes, true, 1.0f / omega, second);
  newest_ ^= 1;  // the buffer just filled with L_f is the next frame's L_{f-1}

  FrameResult& res = result_;
  res.frame = frame_count_++;
  res.omega = omega;
  res.u0 = static_cast<float>(second.sub[static_cast<int>(Subfield::up)]);
  res.d0 = static_cast<float>(second.sub[static_cast<int>(Subfield::down)]);
  res.l0 = static_cast<float>(second.sub[static_cast<int>(Subfield::left)]);
  res.r0 = static_cast<float>(second.sub[static_cast<int>(Subfield::right)]);
  const double k0 = second.sub[0] + second.sub[1] + second.sub[2] + second.sub[3];
  res.k0 = static_cast<float>(k0);
  const float n_cell = static_cast<float>(w_) * static_cast<float>(h_);
  res.ffi = static_cast<float>(first.sum_abs_p_prev / static_cast<double>(n_cell));
  res.ffi_active = res.ffi > params_.t_ffi;

  float kappa = 0.0f;
  if (params_.normalisation == Normalisation::tanh_reading) {
    // Reading of eq. 10: 255 * max(0, tanh((sqrt(K0) - C1 sqrt(n)) / (C2 sqrt(n)))),
    // i.e. a function of sqrt(K0 / n_cell), the RMS-like excitation per cell.
    const float x = (std::sqrt(res.k0 / n_cell) - params_.c1) / params_.c2;
    kappa = x > 0.0f ? 255.0f * portable::tanh(x) : 0.0f;  // the same bits on board and host
  } else {
    kappa = 255.0f / (1.0f + portable::exp(-res.k0 / n_cell));
  }
  res.kappa = kappa;
  if (res.k0 > 0.0f) {
    const float scale = kappa / res.k0;
    res.u = res.u0 * scale;
    res.d = res.d0 * scale;
    res.l = res.l0 * scale;
    res.r = res.r0 * scale;
  } else {
    res.u = res.d = res.l = res.r = 0.0f;
  }

  // Selectivity (params.hpp): on the smoothed potential Kbar.
  const float kbar_prev = kbar_hist_[kbar_head_];  // Kbar_{f-1}
  const float kbar = kbar_prev + params_.rise_smoothing * (res.k0 - kbar_prev);
  res.kbar = kbar;
  // Kbar_{f-w}: w-1 slots back from Kbar_{f-1} in the ring.
  const uint8_t w = params_.rise_window;
  const float kbar_then =
      kbar_hist_[(kbar_head_ + kKbarHistory - (w - 1u)) % kKbarHistory];
  const bool rises = kbar > 0.0f && kbar >= params_.rise_ratio * kbar_then &&
                     kbar_then >= params_.rise_floor * n_cell;
  const float kbar_before =
      kbar_hist_[(kbar_head_ + kKbarHistory - (2u * w - 1u)) % kKbarHistory];
  const bool accelerates = (kbar - kbar_then) >= params_.accel_ratio * (kbar_then - kbar_before);
  const bool sustained = kbar > 0.0f && kbar >= params_.rise_ratio * kbar_then &&
                         kbar_then >= params_.rise_ratio * kbar_before &&
                         kbar_before >= params_.rise_floor * n_cell;
  switch (params_.selectivity) {
    case Selectivity::off: res.rising = true; break;
    case Selectivity::rising_potential: res.rising = rises; break;
    case Selectivity::rising_accelerating: res.rising = rises && accelerates; break;
    case Selectivity::sustained_rise: res.rising = sustained; break;
    case Selectivity::peak_rise: res.rising = peaks_rise(kbar, n_cell); break;
  }
  kbar_head_ = static_cast<uint8_t>((kbar_head_ + 1u) % kKbarHistory);
  kbar_hist_[kbar_head_] = kbar;
  res.spike = kappa >= params_.t_s && !res.ffi_active && res.rising;
  if (res.spike) {
    if (res.consecutive_spikes < UINT16_MAX) ++res.consecutive_spikes;
  } else {
    res.consecutive_spikes = 0;
  }
  res.collision = res.consecutive_spikes >= params_.n_sp;
  res.command = res.collision ? choose_escape(params_.escape_policy, res.u, res.d, res.l, res.r)
                              : EscapeCommand::none;
  return res;
}

bool Core::peaks_rise(float kbar, float n_cell) const {
  // P0 over Kbar_f .. Kbar_{f-w+1}, P1 over Kbar_{f-w} .. Kbar_{f-2w+1},
  // P2 over Kbar_{f-2w} .. Kbar_{f-3w+1}; ring slot k back from the head is Kbar_{f-1-k}.
  const unsigned w = params_.rise_window;
  float peak[3] = {kbar, 0.0f, 0.0f};
  for (unsigned k = 0; k + 1u < 3u * w; ++k) {
    const float v = kbar_hist_[(kbar_head_ + kKbarHistory - k) % kKbarHistory];
    float& p = peak[(k + 1u) / w];
    if (v > p) p = v;
  }
  if (!(peak[0] > 0.0f) || peak[0] < params_.rise_ratio * peak[1] || peak[1] < params_.rise_ratio * peak[2] ||
      peak[2] < params_.rise_floor * n_cell)
    return false;
  return params_.accel_ratio == 0.0f || peak[0] * peak[2] >= params_.accel_ratio * peak[1] * peak[1];
}

}  // namespace lgmd::detail
