# exo graph: the two commands are `make demo` and `make test`; both set up what is missing first.
SHELL := /bin/bash
.PHONY: setup demo test bench clean

setup:
	@tools/setup.sh

demo: setup
	@source tools/env.sh && exo demo $(DEMO_ARGS)

test: setup
	@tools/run_tests.sh $(TEST_ARGS)

bench: setup
	@source tools/env.sh && for b in benchmarks/bench_*.py; do echo "== $$b"; python "$$b" || exit 1; done

clean:
	rm -rf .venv exo_ws/build exo_ws/install exo_ws/log
