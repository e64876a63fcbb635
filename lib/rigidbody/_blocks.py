"""Run a row-wise kernel over a large batch in cache-sized blocks.

exp3 and log3 compute each entry of their result from a few entries of their input with ~50
elementwise numpy operations. On 10^6 items, whole-array temporaries (8 MB each) live in main
memory and the (n, 3, 3) layout forces strided access; in blocks of ``BLOCK`` items the kernel
works on contiguous rows that stay in cache. The loop runs over blocks, never over items.
"""

import numpy as np

#: Items per block: 8192 float64 rows are 64 kB each, so a kernel's temporaries fit in L2 cache.
BLOCK = 8192


def map_blocks(kernel, items, n_out, block=BLOCK):
    """Apply ``kernel(rows_in, rows_out)`` to ``items`` (n, k) block by block; return (n, n_out).

    ``rows_in`` is a (k, m) array holding the block's items as contiguous rows (a scratch copy
    the kernel may overwrite); the kernel writes its (n_out, m) result into ``rows_out``.
    Whatever the kernel returns is collected, one value per block, in the second result.

    >>> def double(rows_in, rows_out):
    ...     np.multiply(rows_in, 2.0, out=rows_out)
    ...     return rows_in.shape[1]
    >>> out, sizes = map_blocks(double, np.arange(10.0).reshape(5, 2), 2, block=2)
    >>> out[:, 1], sizes
    (array([ 2.,  6., 10., 14., 18.]), [2, 2, 1])
    """
    n, k = items.shape
    result = np.empty((n, n_out))
    size = max(1, min(block, n))
    rows_in, rows_out = np.empty((k, size)), np.empty((n_out, size))
    reports = []
    for start in range(0, n, size):
        stop = min(n, start + size)
        block_in, block_out = rows_in[:, : stop - start], rows_out[:, : stop - start]
        np.copyto(block_in, items[start:stop].T)
        reports.append(kernel(block_in, block_out))
        np.copyto(result[start:stop], block_out.T)
    return result, reports
