# firmware: added with the virtual platform
