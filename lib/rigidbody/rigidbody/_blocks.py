"""Run a row-wise kernel over a large batch in cache-sized blocks.

exp3 and log3 compute each entry of their result from a few entries of their input with ~50
elementwise numpy operations. On 10^6 items, whole-array temporaries (8 MB each) live in main
memory and the (n, 3, 3) layout forces strided access; in blocks of ``BLOCK`` items the kernel
works on contiguous rows that stay in cache. The loop runs over blocks, never over items.
"""

import numpy as np

#: Items per block: 8192 float64 rows are 64 kB each, so a kernel's temporaries fit in L2 cache.
BLOCK = 8192


def map_blocks(kernel, items, widths, block=BLOCK):
    """Apply ``kernel(rows_in, rows_out)`` to ``items`` (n, k) block by block; return one (n, width) array per width.

    ``rows_in`` is a (k, m) array holding the block's items as contiguous rows (a scratch copy
    the kernel may overwrite); the kernel writes its results into the (sum(widths), m) array
    ``rows_out``, row by row: the first ``widths[0]`` rows are the first result, and so on.

    >>> def halve_and_double(rows_in, rows_out):
    ...     np.multiply(rows_in[0], 0.5, out=rows_out[0])
    ...     np.multiply(rows_in, 2.0, out=rows_out[1:])
    >>> half, double = map_blocks(halve_and_double, np.arange(10.0).reshape(5, 2), (1, 2), block=2)
    >>> half[:, 0], double[:, 1]
    (array([0., 1., 2., 3., 4.]), array([ 2.,  6., 10., 14., 18.]))
    """
    n, k = items.shape
    bounds = np.cumsum((0, *tuple(widths)))
    results = [np.empty((n, width)) for width in widths]
    size = max(1, min(block, n))
    rows_in, rows_out = np.empty((k, size)), np.empty((bounds[-1], size))
    for start in range(0, n, size):
        stop = min(n, start + size)
        block_in, block_out = rows_in[:, : stop - start], rows_out[:, : stop - start]
        np.copyto(block_in, items[start:stop].T)
        kernel(block_in, block_out)
        for result, first, last in zip(results, bounds[:-1], bounds[1:], strict=True):
            np.copyto(result[start:stop], block_out[first:last].T)
    return results
