# dem: added by its issue
