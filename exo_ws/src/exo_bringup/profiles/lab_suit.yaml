# A lab session with the real suit and shoes, no exoskeleton (NE): the Xsens MVN Network Streamer
# (UDP 127.0.0.1:9763, 240 Hz) -> xsens_ingest -> human_state -> torque_estimator, the ftShoes
# (UDP 127.0.0.1:9764, 1 kHz lines) -> insole_ingest (250 Hz), all recorded by bag_recorder.
# - The suit is ingested and recorded at 240 Hz and estimated at 60 Hz: human_state's
#   `decimation: 4` (params/lab_suit.yaml). Every frame of the 240 Hz chain does not fit on a
#   2-core PC in one process (docs/graph.md, "Estimating a 240 Hz suit at 60 Hz"). `exo reestimate`
#   estimates every frame of the bag afterwards.
# - The chain runs in one process (direct hand-off, the lowest latency) on CPU 1, everything else
#   on CPU 0. On a PC with more cores, give the chain a core no other process uses.
# Run: exo launch lab_suit      (Ctrl-C stops every node and closes the bag, bags/exo_<time>)
# Try it without the hardware: fake_mvn_sender --port 9763 --rate 240 and
#   fake_shoe_sender --port 9764 --rate 1000, each in its own terminal.
env:
  RCUTILS_LOGGING_USE_STDOUT: "1"
  OMP_NUM_THREADS: "1"
  OPENBLAS_NUM_THREADS: "1"
one_process: [xsens_ingest, insole_ingest, human_state, torque_estimator]
cpu_affinity: {one_process: [1], others: [0]}
nodes:
  - {package: exo_estimation, executable: xsens_ingest, name: xsens_ingest,
     parameters: [params/ingest_default.yaml, params/lab_suit.yaml]}
  - {package: exo_estimation, executable: insole_ingest, name: insole_ingest,
     parameters: [params/ingest_default.yaml, params/lab_suit.yaml]}
  - {package: exo_estimation, executable: human_state, name: human_state,
     parameters: [params/ingest_default.yaml, params/lab_suit.yaml]}
  - {package: exo_estimation, executable: torque_estimator, name: torque_estimator,
     parameters: [params/estimator_default.yaml, params/lab_suit.yaml]}
  - {package: exo_bag, executable: bag_recorder, name: bag_recorder, parameters: [params/lab_suit.yaml]}
