fromSystem  7;
