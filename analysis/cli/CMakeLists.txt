# granvdw-analyze executable
