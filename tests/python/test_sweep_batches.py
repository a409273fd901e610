"""How a sweep cuts its runs into Dask tasks (ftc.sweep.client.cut): every run once, in order, and
the default batches taper at the end so that the workers finish close together."""

from ftc.sweep.client import cut, default_batch


def test_every_run_is_in_one_batch_in_order_and_the_last_ones_are_quarter_batches():
    for todo, workers in [(1008, 2), (1000, 2), (10_000, 4), (65, 2), (7, 2), (1, 1)]:
        runs = list(range(todo))
        size = default_batch(todo, workers)
        batches = cut(runs, size, workers)
        assert [r for b in batches for r in b] == runs, (todo, workers)
        assert all(1 <= len(b) <= size for b in batches)
        # The last workers * size runs go in batches of a quarter size (at least one run).
        tail = min(todo, workers * size)
        small = max(1, size // 4)
        assert all(len(b) <= small for b in batches[-(tail // small) :]), (todo, workers, [len(b) for b in batches])


def test_a_chosen_batch_size_is_kept_for_every_batch():
    batches = cut(list(range(120)), 12, 0)
    assert [len(b) for b in batches] == [12] * 10
