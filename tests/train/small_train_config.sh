# Sourced by the strider-train test scripts. strider-train links OpenMPI, whose own start-up
# allocations are not Strider's: no leak report for them under AddressSanitizer.
export ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0
# small_train_config CONFIG OUT writes CONFIG's settings as a run small enough for a test:
# 2 environments of 64 steps per update on 1 thread, 2 epochs, a checkpoint after every update,
# and (where CONFIG evaluates) an evaluation of 3 episodes of at most 0.5 s every 2 updates.
small_train_config() {
  sed -e 's/^\( *steps_per_update:\).*/\1 128/' -e 's/^\( *environments:\).*/\1 2/' -e 's/^\( *threads:\).*/\1 1/' \
      -e 's/^\( *epochs:\).*/\1 2/' -e 's/^\( *checkpoint_every_updates:\).*/\1 1/' \
      -e 's/^\( *evaluate_every_updates:\).*/\1 2/' -e 's/^\( *evaluate_episodes:\).*/\1 3/' \
      -e 's/^\( *evaluate_cap_s:\).*/\1 0.5/' "$1" > "$2"
}
