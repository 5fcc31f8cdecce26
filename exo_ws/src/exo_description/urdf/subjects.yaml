# The project's own human subjects: 48-DoF URDFs generated from anthropometrics by
# exo_estimation.model.anthropometric (Winter's tables), with the 17 Xsens IMUs, the four shoe
# F/T sensor frames and the *HandCOM frames. Heights and masses are published figures only:
# exoSubject01..08 those of IIT's human-gazebo subjects humanSubject01..08 (their README), and
# exoSubjectMean the mean subject of the PAEXO study (seed 003 §III: 179.3 cm, 72.7 kg).
# Regenerate the .urdf files beside this one with `exo make-model --subjects` (a test checks
# that the shipped files are what the generator writes).
subjects:
  exoSubject01: {height_m: 1.68, mass_kg: 62.2, source: "IIT human-gazebo humanSubject01"}
  exoSubject02: {height_m: 1.76, mass_kg: 79.4, source: "IIT human-gazebo humanSubject02"}
  exoSubject03: {height_m: 1.80, mass_kg: 75.4, source: "IIT human-gazebo humanSubject03"}
  exoSubject04: {height_m: 1.82, mass_kg: 72.7, source: "IIT human-gazebo humanSubject04"}
  exoSubject05: {height_m: 1.68, mass_kg: 55.0, source: "IIT human-gazebo humanSubject05"}
  exoSubject06: {height_m: 1.79, mass_kg: 71.2, source: "IIT human-gazebo humanSubject06"}
  exoSubject07: {height_m: 1.78, mass_kg: 78.9, source: "IIT human-gazebo humanSubject07"}
  exoSubject08: {height_m: 1.66, mass_kg: 55.2, source: "IIT human-gazebo humanSubject08"}
  exoSubjectMean: {height_m: 1.793, mass_kg: 72.7, source: "seed 003 §III, mean of the 12 subjects"}
