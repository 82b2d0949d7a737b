# The paper's matrix with every map built from the simulator's exact poses (`build --poses truth`)
# instead of the aligned radar ground truth (the paper's map poses, default `--poses gt`). Everything
# else as configs/experiment.yaml. It separates the error the map's poses put into every run from
# what the map type and the method change (README, "The experiment").
map_types: [baseline, static]
methods: [baseline, filtered, static, combined]
particles: 500
seed: 1
threads_per_job: 1
build_args: [--poses, truth]
