# Cosimulation suites (golden == HLS C-sim == RTL) are added by the kernels' folders.
