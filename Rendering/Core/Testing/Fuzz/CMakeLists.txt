# The fuzz driver of the core (random cases straight into the ray caster, the reference and the
# brick ranges). Testing/Sanitizers builds it with ASan and UBSan and the baseline kernel; the main
# build with the kernel it runs (Rendering/Core/Testing).
set(HYBRIDVOLUME_FUZZ_SEED 1 CACHE STRING "Seed of the fuzz run")
set(HYBRIDVOLUME_FUZZ_SECONDS 30 CACHE STRING "Seconds after which the fuzz run starts no case")
add_executable(hvFuzzRayCaster FuzzRayCaster.cxx)
target_link_libraries(hvFuzzRayCaster PRIVATE HybridVolume::RenderingCore Threads::Threads)
add_test(NAME Fuzz.RayCaster
  COMMAND hvFuzzRayCaster --seed "${HYBRIDVOLUME_FUZZ_SEED}" --iterations 100000000
    --time-limit "${HYBRIDVOLUME_FUZZ_SECONDS}")
# The time limit bounds the cases started; the frame timeout (5 s) the last one.
math(EXPR fuzz_timeout "${HYBRIDVOLUME_FUZZ_SECONDS} + 120")
set_tests_properties(Fuzz.RayCaster PROPERTIES LABELS "HybridVolume;fuzz" TIMEOUT ${fuzz_timeout})
