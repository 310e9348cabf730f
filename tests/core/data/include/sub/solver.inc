// no header: a bare list of entries
nIter       10;
tolerance   1e-6;
