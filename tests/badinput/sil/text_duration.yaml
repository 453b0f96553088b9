duration: ten
