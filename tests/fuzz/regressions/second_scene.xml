<scene><static/></scene><scene/>
