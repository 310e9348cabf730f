fromConstant 8;
