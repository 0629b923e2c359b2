#!/usr/bin/env bash
# The host tree under sanitizers, each in its own build folder:
#   build-asan: everything with AddressSanitizer + UndefinedBehaviorSanitizer
#               (the rig, both firmware processes and every tool are
#               instrumented), and the whole suite on it: every test the
#               README's test command runs, trials included, the tests on the
#               public stimuli, and the board images in the STM32F407
#               emulator (built by 50-board); uninstrumented only: the
#               SocketCAN tests, which need User-Mode Linux (30-socketcan),
#               the two seed sweeps (label seed_sweep: trial.hovering_sweep
#               and trial.arena_margin fly the same scenarios over 10 and 2
#               seeds, 52 trials, natively the two longest tests; every code
#               path they take runs under ASan in the single trials),
#               and the two board trials labelled whole_flight
#               (trial.board_hil_hover, trial.board_radio: 50-board), which
#               fly whole flights at a quarter speed under ASan (530 s of
#               the step); the image paths they drive, the HIL FC's bxCAN
#               and the FC's radio on SPI1, stay under ASan in
#               BoardEndpointImages.HilFcFindsItsSensorsOverCan and
#               BoardEndpointRadio.*;
#   build-tsan: ThreadSanitizer on the threaded parts: the renderer's row
#               threads, the shared-memory rings and channels, the process
#               supervision (firmware processes, the child guard), and a
#               board image's quanta in a thread of their own (QuantumWorker;
#               the FC image with own_thread, with the board images).
# Any sanitizer report fails the step. Prints how long each part took.
#   SANITIZERS_ONLY=asan|tsan   run one of the two
set -euo pipefail
cd "$(dirname "$0")/../.."
jobs=${RIG_JOBS:-$(nproc)}
only=${SANITIZERS_ONLY:-}

configure() {  # <build dir> <flags> <extra cmake args...>
  local dir=$1 flags=$2
  shift 2
  local extra=()
  if [ ! -f "$dir/CMakeCache.txt" ] && command -v ninja >/dev/null; then extra+=(-G Ninja); fi
  if command -v ccache >/dev/null; then
    extra+=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  cmake -S . -B "$dir" "${extra[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRIG_BUILD_BENCHMARKS=OFF -DRIG_WERROR=OFF \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" "$@" >/dev/null
}

status=0
if [ -z "$only" ] || [ "$only" = asan ]; then
  t0=$SECONDS
  # -O1: ASan's own advice for speed; it also halves the build against -O2,
  # which is what keeps the whole suite inside CI's time.
  configure build-asan "-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG"
  cmake --build build-asan -j "$jobs"
  t_build=$((SECONDS - t0))
  # Leaks are reported too; a report ends the process with an error.
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1:exitcode=86
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # OpenCV's gphoto2 backend, tried for a file no other backend opens,
  # probes USB cameras through libgphoto2/libusb and leaks what it found
  # (LeakSanitizer: libusb_get_device_list, gp_port_usb_find_device). Not
  # this project's memory, and no camera is wanted: the backend is left out.
  export OPENCV_VIDEOIO_PRIORITY_GPHOTO2=0
  t1=$SECONDS
  # The README's test selection but the seed sweeps, then the stimuli and the board images.
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -LE 'stimuli|socketcan|board|seed_sweep' || status=1
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -L stimuli -LE board || status=1
  board_images=${RIG_BOARD_BUILD_DIR:-build-arm}/bin
  if [ -d "$board_images" ]; then
    RIG_BOARD_IMAGES_DIR="$(cd "$board_images" && pwd)" \
      ctest --test-dir build-asan --output-on-failure --no-tests=error -j "$jobs" -L board -LE whole_flight || status=1
  else
    echo "sanitizers: no board images in $board_images (50-board builds them): board tests not run" >&2
    status=1
  fi
  echo "sanitizers: ASan+UBSan: build ${t_build} s, whole suite $((SECONDS - t1)) s"
  unset ASAN_OPTIONS UBSAN_OPTIONS OPENCV_VIDEOIO_PRIORITY_GPHOTO2
fi

if [ -z "$only" ] || [ "$only" = tsan ]; then
  t0=$SECONDS
  configure build-tsan "-fsanitize=thread -fno-omit-frame-pointer"
  threaded=(rig_render_test hal_host_channel_test hal_host_fd_can_link_test rig_process_test
            rig_process_guard_test rig_board_tests)
  cmake --build build-tsan -j "$jobs" --target "${threaded[@]}" rig_board_image_tests
  t_build=$((SECONDS - t0))
  # handle_segv=0: the crash tests' firmware must die by its signal, not TSan's report.
  export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:exitcode=66:handle_segv=0
  t1=$SECONDS
  for t in "${threaded[@]}"; do
    echo "== TSan: $t"
    "build-tsan/bin/$t" --gtest_brief=1 || status=1
  done
  board_images=${RIG_BOARD_BUILD_DIR:-build-arm}/bin
  echo "== TSan: rig_board_image_tests (own_thread)"
  RIG_BOARD_IMAGES_DIR="$board_images" build-tsan/bin/rig_board_image_tests --gtest_brief=1 \
    --gtest_filter='*OwnThread*' || status=1
  echo "sanitizers: TSan: build ${t_build} s, ${threaded[*]} rig_board_image_tests $((SECONDS - t1)) s"
  unset TSAN_OPTIONS
fi
exit $status
