# Benchmarks (Google Benchmark) come with the speed issue.
