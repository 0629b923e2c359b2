#pragma once
// The competitive LGMD (C-LGMD) of the seed paper, one frame at a time.
//
// Layers (docs/lgmd_model.md): P = L_f - L_{f-1}; E = P; I = P_{f-1} (*) w_I
// (5x5 seed mask, one frame delayed); S = E - W_I*I; Ce = S (*) ones(3,3)/9;
// omega = delta_c + max|Ce| / C_w; G = S*Ce/omega, kept where G*C_de >= T_de;
// four diagonal subfield sums U0, D0, L0, R0 of |G~| (their sum is K0); kappa
// (eq. 10, tanh reading); U, D, L, R = X0/K0 * kappa; spike, collision after
// n_sp spiking frames; escape command (Algorithm 1).
//
// Borders: every convolution treats pixels outside the image as 0 (MATLAB
// conv2(..., 'same')), on every path (library, benchmark reference, tests).
// First frame after configure()/reset(): it has no predecessor, so P_0 = 0.
//
// Memory: BasicModel<MaxW, MaxH> holds all its storage inline (no heap, no
// OS calls, no exceptions): two luminance frames (2 bytes per pixel of the
// maximum size) plus a few float row buffers. Nothing whole-frame is stored as float:
// omega needs max|Ce| of the whole frame before any G is known, so process()
// makes two fused row passes over the frame (pass 1: max|Ce| and FFI; pass 2:
// G and the subfield sums), recomputing S from the integer P rows. That keeps
// lgmd::Model (160x120 maximum) at ~39 KB, beside the camera buffers of an
// STM32F4 (a stored float S would need 77 KB more).
#include <cstddef>
#include <cstdint>

#include "lgmd/params.hpp"
#include "protocols/escape_command.hpp"
#include "lgmd/subfield.hpp"

namespace lgmd {

// The escape command and its names are the protocol's (one type from the
// model to the flight controller).
using EscapeCommand = protocols::EscapeCommand;
using protocols::to_string;

// The DCMD decision for given potentials (exposed for tests and tools).
EscapeCommand choose_escape(EscapePolicy policy, float u, float d, float l, float r);

struct FrameResult {
  uint32_t frame = 0;  // frames processed since configure()/reset(), first is 0
  // Normalised C-LGMD potentials (eq. 11-14), each in [0, 255], summing to kappa.
  float u = 0.0f, d = 0.0f, l = 0.0f, r = 0.0f;
  float kappa = 0.0f;  // eq. 10 (reading selected in Params), [0, 255]
  float ffi = 0.0f;    // F_f = sum|P_{f-1}| / n_cell  [luminance units per cell]
  bool ffi_active = false;  // ffi > T_FFI: spikes suppressed
  bool spike = false;       // eq. 15 (with FFI and the selectivity rule)
  bool collision = false;   // eq. 16: the last n_sp frames all spiked
  EscapeCommand command = EscapeCommand::none;  // Algorithm 1 while collision
  // Unnormalised subfield sums (eq. 4-7) and K0 = u0 + d0 + l0 + r0 (eq. 8-9).
  float u0 = 0.0f, d0 = 0.0f, l0 = 0.0f, r0 = 0.0f, k0 = 0.0f;
  float omega = 0.0f;    // delta_c + max|Ce| / C_w of this frame
  float kbar = 0.0f;     // smoothed K0 of the selectivity rule
  bool rising = false;   // passed the selectivity rule (always true when it is off)
  uint16_t consecutive_spikes = 0;  // saturating count of spiking frames in a row
};

namespace detail {

// Buffers a Core works in; BasicModel owns them.
struct Storage {
  uint8_t* lum[2];          // L_{f-1}, L_{f-2} (roles swap every frame), max_w*max_h
  float* p_prev_rows;       // 5 rows of P_{f-1}, each max_w + 4 (2 zero columns per side)
  float* col_a;             // max_w + 4: P(y-1) + P(y+1) per column
  float* col_b;             // max_w + 4: P(y-2) + P(y+2) per column
  float* p_now;             // max_w: P_f of the row being computed
  float* s_rows;            // 3 rows of S, each max_w + 2 (1 zero column per side)
  float* ce_col;            // max_w + 2: vertical 3-sums of S (padded like s_rows)
  float* g_row;             // max_w: G~ of the row being summed
  uint16_t* row_left_end;   // max_h: [0, left_end) is Left
  uint16_t* row_right_begin;  // max_h: [right_begin, w) is Right; between: Up or Down
  float* s_frame;           // nullptr, or max_h rows of S*Ce, each max_w + 2 (FrameStorage::keep_s)
  uint16_t max_w;
  uint16_t max_h;
};

// The model's algorithm, independent of the storage size.
class Core {
 public:
  explicit Core(const Storage& storage) : st_(storage) {}
  bool configure(const Params& params, uint16_t width, uint16_t height);
  const FrameResult& process(const uint8_t* luminance, uint32_t stride_bytes,
                             uint32_t pixel_step_bytes);
  void reset();

  bool configured() const { return configured_; }
  const char* error() const { return error_; }
  const Params& params() const { return params_; }
  uint16_t width() const { return w_; }
  uint16_t height() const { return h_; }
  const FrameResult& last() const { return result_; }
  uint32_t faults() const { return faults_; }

 private:
  struct PassOutput {
    float max_abs_ce;
    double sum_abs_p_prev;
    double sub[4];  // indexed by Subfield
  };
  void run_pass(const uint8_t* in, uint32_t stride, uint32_t step, bool second,
                float inv_omega, PassOutput& out);
  void compute_p_prev_row(int y, float* dst);
  void compute_s_row(int y, const uint8_t* in, uint32_t stride, uint32_t step, float* dst);
  void copy_input_row(int y, const uint8_t* in, uint32_t stride, uint32_t step, uint8_t* dst);
  void finish_frame(const PassOutput& sums, float max_abs_ce, double sum_abs_p_prev);

  Storage st_;
  Params params_{};
  uint16_t w_ = 0, h_ = 0;
  bool configured_ = false;
  bool have_frame_ = false;
  uint8_t newest_ = 0;  // index into st_.lum of L_{f-1}
  const char* error_ = "not configured";
  FrameResult result_{};
  // The peak_rise rule on this frame's Kbar and the ring (params.hpp).
  bool peaks_rise(float kbar, float n_cell) const;
  // Kbar of the last kKbarHistory frames (ring; kbar_hist_[kbar_head_] is
  // Kbar_{f-1}); frames before the first count as 0. Holds Kbar_{f-3w+1} for
  // rise_window w <= kMaxRiseWindow.
  float kbar_hist_[kKbarHistory] = {};
  uint8_t kbar_head_ = 0;
  uint32_t frame_count_ = 0;
  uint32_t faults_ = 0;  // process() calls refused (not configured, null input)
};

}  // namespace detail

// Whether S is kept for the whole frame between the two passes.
enum class FrameStorage : uint8_t {
  // Pass 2 recomputes S from the P rows: 2 bytes per pixel in all. The board.
  recompute_s = 0,
  // Pass 1 keeps S*Ce (4 more bytes per pixel) and pass 2 only scales,
  // thresholds and sums it: about 2x faster, for hosts with memory to spare.
  // The same results, bit for bit.
  keep_s = 1,
};

template <uint16_t MaxWidth, uint16_t MaxHeight,
          FrameStorage Frame = FrameStorage::recompute_s>
class BasicModel {
  static_assert(MaxWidth >= 1 && MaxHeight >= 1, "empty model");
  static_assert(MaxWidth <= 4096 && MaxHeight <= 4096, "sizes are 16-bit with headroom");

 public:
  static constexpr uint16_t max_width = MaxWidth;
  static constexpr uint16_t max_height = MaxHeight;
  static constexpr FrameStorage frame_storage = Frame;

  BasicModel() : core_(storage()) {}
  BasicModel(const BasicModel&) = delete;  // the core points into this object
  BasicModel& operator=(const BasicModel&) = delete;

  // False (and error() says why) when the size is 0 or above the maximum, or a
  // parameter is out of range; the model is then unconfigured.
  bool configure(const Params& params, uint16_t width, uint16_t height) {
    return core_.configure(params, width, height);
  }
  // One 8-bit luminance frame of the configured size: row y starts at
  // luminance + y*stride_bytes, pixel x at + x*pixel_step_bytes (2 reads the Y
  // bytes of YUV422 in place). Unconfigured or null input: the previous
  // result is returned unchanged and faults() counts it.
  const FrameResult& process(const uint8_t* luminance, uint32_t stride_bytes,
                             uint32_t pixel_step_bytes = 1) {
    return core_.process(luminance, stride_bytes, pixel_step_bytes);
  }
  // Forget all frames; the next frame is treated as the first.
  void reset() { core_.reset(); }

  bool configured() const { return core_.configured(); }
  const char* error() const { return core_.error(); }
  const Params& params() const { return core_.params(); }
  uint16_t width() const { return core_.width(); }
  uint16_t height() const { return core_.height(); }
  const FrameResult& last() const { return core_.last(); }
  uint32_t faults() const { return core_.faults(); }

 private:
  static constexpr size_t kPixels = size_t{MaxWidth} * MaxHeight;
  static constexpr size_t kPadP = size_t{MaxWidth} + 4;
  static constexpr size_t kPadS = size_t{MaxWidth} + 2;

  detail::Storage storage() {
    return detail::Storage{{lum0_, lum1_}, p_prev_rows_, col_a_, col_b_, p_now_, s_rows_,
                           ce_col_, g_row_, row_left_end_, row_right_begin_,
                           Frame == FrameStorage::keep_s ? s_frame_ : nullptr, MaxWidth, MaxHeight};
  }

  uint8_t lum0_[kPixels];
  uint8_t lum1_[kPixels];
  float p_prev_rows_[5 * kPadP];
  float col_a_[kPadP];
  float col_b_[kPadP];
  float p_now_[MaxWidth];
  float s_rows_[3 * kPadS];
  float ce_col_[kPadS];
  float g_row_[MaxWidth];
  uint16_t row_left_end_[MaxHeight];
  uint16_t row_right_begin_[MaxHeight];
  float s_frame_[Frame == FrameStorage::keep_s ? size_t{MaxHeight} * kPadS : 1];
  detail::Core core_;
};

// The board's model: 99x72 at run time by default, up to 160x120.
using Model = BasicModel<160, 120>;
// The same, keeping S*Ce between the passes (host tools: faster, +77 KB).
using HostModel = BasicModel<160, 120, FrameStorage::keep_s>;

inline constexpr uint16_t kDefaultWidth = 99;
inline constexpr uint16_t kDefaultHeight = 72;

}  // namespace lgmd
