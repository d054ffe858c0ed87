# The project's accuracy targets at 1080p (label 'accuracy'): a campaign short
# enough for CI — a 45 s free swing (with 25 s the fitted pivot was 1.45 px
# off, with 45 s 0.38 px: measured), two 20 s wind runs, low and middle with
# a hand passing over the ball, and the default campaign's whole 60 s run over
# the bookshelf (the θ target is an RMS over a run of that length; the ramp's
# transient alone takes a 20 s run at 70 % to 0.021°) — through `windbob run`
# with the pivot fitted, every target checked by windbob_angle_accuracy --check.
# scripts/bench.sh checks the same targets on the full 60 s default campaign.
add_test(NAME windbob_accuracy_1080p
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/full_scale_accuracy.sh ${WINDBOB_STAGE_BIN_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/campaign.json)
set_tests_properties(windbob_accuracy_1080p PROPERTIES LABELS accuracy TIMEOUT 1800
  # Other tests' runs would slow it; its cost is the CI budget's largest share.
  RUN_SERIAL TRUE)
