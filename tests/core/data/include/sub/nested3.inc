level3      3;
