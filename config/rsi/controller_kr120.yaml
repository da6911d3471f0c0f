# p2pvs rsi-controller with the Simbody KR120 R2500 pro behind it (through its joint servo: RIst is the simulated,
# measured TCP). Pair it with config/rsi/servo_rsi_kr120.yaml. The other keys: config/rsi/controller.yaml.
scenario: ../paper_experiment_kr120.yaml
