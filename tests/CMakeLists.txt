# Cross-stage tests: the tools' Run... functions (exit codes, pinned messages) and the pipeline
# end to end. Unit tests live beside each stage in lib/<stage>/test/.
