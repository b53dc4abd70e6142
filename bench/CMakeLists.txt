# Benchmarks (Google Benchmark) come with the performance work.
